#pragma once
// Host work over [0, n) in two halves at once: body(0, n / 2) on the caller's thread and
// body(n / 2, n) on a new one, when n >= min_split (else one call, body(0, n); split_point says
// which). Where the machine has one hardware thread, or no thread can be started, the two halves run
// one after the other here: the calls, and so the result, do not depend on the machine. Meant for
// serial host work that runs while the other core is idle, e.g. the preparation of an OpenCL launch
// on a CPU device before the kernel takes every core: the caller waits in join (it never spins), and
// no thread outlives the call. The halves must write disjoint outputs. An exception of either half is
// rethrown here after both have ended (the first half's if both threw).
#include <cstddef>
#include <exception>
#include <system_error>
#include <thread>

namespace cm {

// Where split_in_two splits [0, n): n / 2, or n when it makes one call.
inline size_t split_point(size_t n, size_t min_split) { return n < 2 || n < min_split ? n : n / 2; }

template <class Body>
void split_in_two(size_t n, size_t min_split, const Body& body) {
  const size_t mid = split_point(n, min_split);
  if (mid == n) {
    body(size_t(0), n);
    return;
  }
  std::exception_ptr first, second;
  std::thread helper;
  if (std::thread::hardware_concurrency() >= 2) {
    try {
      helper = std::thread([&] {
        try {
          body(mid, n);
        } catch (...) {
          second = std::current_exception();
        }
      });
    } catch (const std::system_error&) {  // no thread to be had: both halves on this one
    }
  }
  if (!helper.joinable()) {
    body(size_t(0), mid);
    body(mid, n);
    return;
  }
  try {
    body(size_t(0), mid);
  } catch (...) {
    first = std::current_exception();
  }
  helper.join();
  if (first) std::rethrow_exception(first);
  if (second) std::rethrow_exception(second);
}

}  // namespace cm
