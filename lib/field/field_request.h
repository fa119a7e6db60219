#pragma once
// What a field evaluation returns and where it runs.
#include <string>

#include "field/head_model.h"

namespace cm::field {

// E = -dI/dt * A (V/m), B (T), A (T*m); B and A per ampere of coil current times `current`.
enum class Quantity { E, B, A };
// auto: OpenCL when a platform with a device exists, else the CPU reference (one note on stderr).
enum class Device { Auto, Cpu, OpenCL };

struct FieldRequest {
  Quantity quantity = Quantity::E;
  double didt = 1e6;     // A/s, scales E (default 1 A/us, as SimNIBS)
  double current = 1.0;  // A, scales B and A
  Device device = Device::Auto;
  HeadModel head_model;  // air, or the sphere E is computed in (E only; field/head_model.h)
};

Quantity parse_quantity(const std::string& s);  // "E" | "B" | "A"; throws InputError
Device parse_device(const std::string& s);      // "auto" | "cpu" | "opencl"; throws InputError
const char* quantity_name(Quantity q);          // "E", "B", "A"
const char* device_name(Device d);              // "auto", "cpu", "opencl"

// Auto -> OpenCL if available else Cpu (and prints one line on stderr, once per process);
// OpenCL when no platform exists throws InputError.
Device resolve_device(Device requested);

// Throws InputError when didt or current is not finite or beyond limits::kMaxDidt / kMaxCurrent,
// or the head model is a sphere for B or A (it changes E only) or fails validate_head_model.
void validate_request(const FieldRequest& request);

// The factor that turns the kernels' per-ampere A or B into the requested quantity.
double quantity_scale(const FieldRequest& request);

}  // namespace cm::field
