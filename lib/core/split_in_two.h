#pragma once
// Host work over [0, n) in two halves at once: body(0, n / 2) on the caller's thread and
// body(n / 2, n) on a new one, when n >= min_split (else one call, body(0, n); split_point says
// which). Meant for serial host work that runs while the other core is idle, e.g. the preparation of
// an OpenCL launch on a CPU device before the kernel takes every core. The caller waits on a
// condition variable (it never spins). If the helper has not started the second half by the time the
// caller is done with the first (no core free: a loaded machine), the caller runs it too, and the
// helper, when it is scheduled, finds it taken and ends without touching anything but its own shared
// state; so a busy machine costs one thread start, not a wait for a core. Where the machine has one
// hardware thread, or no thread can be started, the caller runs both halves. The calls, and so the
// result, do not depend on who runs them; the halves must write disjoint outputs. An exception of
// either half is rethrown here after both halves have ended (the first half's if both threw).
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <memory>
#include <mutex>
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
  struct Second {
    std::atomic<bool> taken{false};  // by the helper or the caller, whichever comes first
    std::mutex m;
    std::condition_variable cv;
    bool done = false;  // the helper ran it
    std::exception_ptr error;
  };
  const auto second = std::make_shared<Second>();
  static const bool two_threads = std::thread::hardware_concurrency() >= 2;  // a file read in glibc: once
  if (two_threads) {
    try {
      const Body* b = &body;  // dereferenced only once the helper has the half, while the caller waits
      std::thread([second, b, mid, n] {
        if (second->taken.exchange(true)) return;
        try {
          (*b)(mid, n);
        } catch (...) {
          second->error = std::current_exception();
        }
        std::lock_guard<std::mutex> lock(second->m);
        second->done = true;
        second->cv.notify_one();
      }).detach();
    } catch (const std::system_error&) {  // no thread to be had: both halves on this one
    }
  }
  std::exception_ptr first;
  try {
    body(size_t(0), mid);
  } catch (...) {
    first = std::current_exception();
  }
  if (!second->taken.exchange(true)) {
    try {
      body(mid, n);
    } catch (...) {
      second->error = std::current_exception();
    }
  } else {
    std::unique_lock<std::mutex> lock(second->m);
    second->cv.wait(lock, [&] { return second->done; });
  }
  if (first) std::rethrow_exception(first);
  if (second->error) std::rethrow_exception(second->error);
}

}  // namespace cm
