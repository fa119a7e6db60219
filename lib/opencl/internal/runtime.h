#pragma once
// Internal to the modules that run kernels (not installed): the OpenCL context, one in-order
// queue, cached programs, error checks, uploads and readbacks. See opencl/opencl_runtime.h for
// the public side and opencl/internal/kernel_args.h for kernel arguments and launches.
#include <CL/opencl.hpp>
#include <algorithm>
#include <string>
#include <vector>

#include "core/point_matrix.h"

namespace cm::opencl {

struct Runtime {
  cl::Context context;
  cl::Device device;
  cl::CommandQueue queue;
  std::string device_name;  // "<platform>: <device>"
  bool device_is_cpu = false;
};

// The shared runtime; throws std::runtime_error when no device exists (check available()).
Runtime& runtime();

// The program built from kernels/<file> (e.g. "coil_field.cl"), built once and cached.
cl::Program& program(const std::string& file);

// A kernel object from a cached program. Kernels are not thread-safe: callers that run
// concurrently must each take their own (this returns a fresh cl::Kernel every call).
cl::Kernel kernel(const std::string& file, const std::string& name);

// Throws std::runtime_error naming `what` when an OpenCL call failed.
void check(cl_int status, const std::string& what);

// Read-only device copy of host values (at least one element is allocated, so empty is fine).
template <class T>
cl::Buffer upload(const std::vector<T>& values) {
  const std::vector<T> one(values.empty() ? 1 : 0, T{});
  const std::vector<T>& v = values.empty() ? one : values;
  cl_int err = CL_SUCCESS;
  cl::Buffer b(runtime().context, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, sizeof(T) * v.size(),
               const_cast<T*>(v.data()), &err);
  check(err, "uploading a buffer");
  return b;
}
// N x 3 points as float (x, y, z per row).
cl::Buffer upload_points(const PointsRef& points);
// An uninitialised device buffer of `count` elements of T.
template <class T>
cl::Buffer device_buffer(size_t count, cl_mem_flags flags = CL_MEM_READ_WRITE) {
  cl_int err = CL_SUCCESS;
  cl::Buffer b(runtime().context, flags, sizeof(T) * std::max<size_t>(count, 1), nullptr, &err);
  check(err, "allocating a device buffer");
  return b;
}

// Blocking readbacks: `count` floats as double, N x 3 float points as double.
void read_floats(const cl::Buffer& buffer, size_t count, double* out, const std::string& what);
PointMatrix read_points(const cl::Buffer& buffer, size_t n);

// `count` elements of T of `buffer` from byte `offset`, mapped for the host (blocking; zero-copy on
// CPU devices); unmap_buffer when done. Errors name `what`.
template <class T>
T* map_buffer(const cl::Buffer& buffer, cl_map_flags flags, size_t offset, size_t count, const std::string& what) {
  cl_int err = CL_SUCCESS;
  void* p = runtime().queue.enqueueMapBuffer(buffer, CL_TRUE, flags, offset, sizeof(T) * count, nullptr, nullptr, &err);
  check(err, "mapping " + what);
  return static_cast<T*>(p);
}
void unmap_buffer(const cl::Buffer& buffer, const void* mapped, const std::string& what);

}  // namespace cm::opencl
