#include "field/field_request.h"

#include <atomic>
#include <cstdio>

#include "core/input_error.h"
#include "core/limits.h"
#include "core/validate.h"
#include "opencl/opencl_runtime.h"

namespace cm::field {

Quantity parse_quantity(const std::string& s) {
  if (s == "E" || s == "e") return Quantity::E;
  if (s == "B" || s == "b") return Quantity::B;
  if (s == "A" || s == "a") return Quantity::A;
  throw InputError("unknown quantity '" + s + "' (expected E, B or A)");
}

Device parse_device(const std::string& s) {
  if (s == "auto") return Device::Auto;
  if (s == "cpu") return Device::Cpu;
  if (s == "opencl") return Device::OpenCL;
  throw InputError("unknown device '" + s + "' (expected auto, cpu or opencl)");
}

const char* quantity_name(Quantity q) { return q == Quantity::E ? "E" : q == Quantity::B ? "B" : "A"; }
const char* device_name(Device d) { return d == Device::Auto ? "auto" : d == Device::Cpu ? "cpu" : "opencl"; }

Device resolve_device(Device requested) {
  if (requested == Device::Cpu) return Device::Cpu;
  bool ok = opencl::available();
  if (requested == Device::OpenCL) {
    if (!ok) throw InputError("--device opencl: no OpenCL platform with a device was found (use auto or cpu)");
    return Device::OpenCL;
  }
  if (ok) return Device::OpenCL;
  static std::atomic<bool> told{false};
  if (!told.exchange(true)) std::fprintf(stderr, "corticomap: no OpenCL platform found, using the CPU reference\n");
  return Device::Cpu;
}

void validate_request(const FieldRequest& r) {
  require_magnitude(r.didt, limits::kMaxDidt, "didt", "A/s");
  require_magnitude(r.current, limits::kMaxCurrent, "current", "A");
  if (r.head_model.kind == HeadModelKind::Sphere && r.quantity != Quantity::E)
    throw InputError(std::string("head model sphere: it changes E only (the coil's B and A are those in air); "
                                 "got quantity ") +
                     quantity_name(r.quantity));
  validate_head_model(r.head_model);
}

double quantity_scale(const FieldRequest& r) { return r.quantity == Quantity::E ? -r.didt : r.current; }

}  // namespace cm::field
