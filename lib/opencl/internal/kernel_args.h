#pragma once
// Kernel arguments described once. An argument struct lists its members in the kernel's parameter
// order in `fields()` (std::tie); members that are themselves argument structs (a coil, a grid)
// are flattened. set_args sets them all and checks the count against the kernel's signature, so a
// struct that disagrees with its kernel fails loudly instead of shifting arguments:
//
//   struct GridFieldArgs {
//     DeviceGrid grid; cl::Buffer pose, points; cl_int n; cl_float scale; cl::Buffer out;
//     auto fields() const { return std::tie(grid, pose, points, n, scale, out); }
//   };
//   opencl::run("grid_field.cl", "grid_field", args, n);
//
// Launches are 1-D over `items` work-items with a work-group size taken from the device and the
// kernel (CL_KERNEL_WORK_GROUP_SIZE, CL_KERNEL_PREFERRED_WORK_GROUP_SIZE_MULTIPLE), so the same
// code runs on CPU devices (PoCL) and GPUs.
#include <stdexcept>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>

#include "opencl/internal/runtime.h"

namespace cm::opencl {
namespace detail {
template <class T, class = void>
struct has_fields : std::false_type {};
template <class T>
struct has_fields<T, std::void_t<decltype(std::declval<const T&>().fields())>> : std::true_type {};

template <class T>
cl_uint set_arg(cl::Kernel& k, cl_uint index, const T& value, const std::string& what) {
  if constexpr (has_fields<T>::value) {
    std::apply([&](const auto&... f) { ((index = set_arg(k, index, f, what)), ...); }, value.fields());
    return index;
  } else {
    check(k.setArg(index, value), what + " argument " + std::to_string(index));
    return index + 1;
  }
}
}  // namespace detail

// Sets every argument of `args` (see above); throws when their number differs from the kernel's.
template <class Args>
void set_args(cl::Kernel& k, const Args& args, const std::string& what) {
  const cl_uint n = detail::set_arg(k, 0, args, what);
  const cl_uint expected = k.getInfo<CL_KERNEL_NUM_ARGS>();
  if (n != expected)
    throw std::logic_error(what + ": " + std::to_string(n) + " arguments set, the kernel takes " +
                           std::to_string(expected));
}

// Work-group size for a 1-D launch of k on the device: 64 on CPU devices, 128 otherwise, never
// above what the device allows for this kernel, a multiple of the kernel's preferred multiple.
size_t local_size(const cl::Kernel& k);

// Rounds n up to a multiple of local.
inline size_t round_up(size_t n, size_t local) { return (n + local - 1) / local * local; }

// Enqueues k over `items` work-items (rounded up to whole work-groups; kernels guard the tail).
void launch(cl::Kernel& k, size_t items, const std::string& what);

// kernel(file, name) + set_args + launch.
template <class Args>
void run(const std::string& file, const std::string& name, const Args& args, size_t items) {
  cl::Kernel k = kernel(file, name);
  set_args(k, args, name);
  launch(k, items, name);
}

}  // namespace cm::opencl
