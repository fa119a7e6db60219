// split_in_two (core/split_in_two.h): which calls it makes, that they cover [0, n) once, and that an
// exception of either half reaches the caller after both halves have ended; that the halves run at
// once, and each once whoever takes the second.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>

#include "core/split_in_two.h"

using namespace cm;

namespace {

std::vector<std::pair<size_t, size_t>> calls(size_t n, size_t min_split) {
  std::mutex m;
  std::vector<std::pair<size_t, size_t>> c;
  split_in_two(n, min_split, [&](size_t begin, size_t end) {
    std::lock_guard<std::mutex> lock(m);
    c.emplace_back(begin, end);
  });
  std::sort(c.begin(), c.end());
  return c;
}

}  // namespace

TEST(SplitInTwo, CallsTwoHalvesFromMinSplitOnAndOneCallBelow) {
  using Calls = std::vector<std::pair<size_t, size_t>>;
  EXPECT_EQ(calls(0, 0), (Calls{{0, 0}}));
  EXPECT_EQ(calls(1, 0), (Calls{{0, 1}}));
  EXPECT_EQ(calls(99, 100), (Calls{{0, 99}}));
  EXPECT_EQ(calls(100, 100), (Calls{{0, 50}, {50, 100}}));
  EXPECT_EQ(calls(101, 100), (Calls{{0, 50}, {50, 101}}));
  EXPECT_EQ(split_point(99, 100), 99u);
  EXPECT_EQ(split_point(101, 100), 50u);
  // Every index once, whichever thread wrote it.
  std::vector<int> hits(100001, 0);
  split_in_two(hits.size(), 1000, [&](size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i) ++hits[i];
  });
  EXPECT_EQ(std::count(hits.begin(), hits.end(), 1), static_cast<long>(hits.size()));
}

TEST(SplitInTwo, RethrowsAfterBothHalvesEnded) {
  for (size_t failing : {size_t(0), size_t(50)}) {
    std::atomic<int> ended{0};
    try {
      split_in_two(100, 10, [&](size_t begin, size_t) {
        ++ended;
        if (begin == failing) throw std::runtime_error("half at " + std::to_string(begin));
      });
      ADD_FAILURE() << "no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(e.what(), "half at " + std::to_string(failing));
    }
    EXPECT_EQ(ended.load(), 2);
  }
  // Both throw: the first half's.
  try {
    split_in_two(100, 10, [](size_t begin, size_t) { throw std::runtime_error("half at " + std::to_string(begin)); });
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "half at 0");
  }
}

// The second half runs on the helper while the first is still running: the first half waits (up to
// 20 s) for the second to start, which only the helper can do then.
TEST(SplitInTwo, RunsTheHalvesAtOnce) {
  if (std::thread::hardware_concurrency() < 2) GTEST_SKIP() << "one hardware thread: the halves run in turn";
  std::mutex m;
  std::condition_variable cv;
  bool second_started = false, first_saw_it = false;
  split_in_two(2, 2, [&](size_t begin, size_t) {
    std::unique_lock<std::mutex> lock(m);
    if (begin == 0) {
      first_saw_it = cv.wait_for(lock, std::chrono::seconds(20), [&] { return second_started; });
    } else {
      second_started = true;
      cv.notify_all();
    }
  });
  EXPECT_TRUE(first_saw_it);
}

// Whoever takes the second half (the helper, or the caller when the helper has not started yet), each
// half runs once per call.
TEST(SplitInTwo, EachHalfRunsOnceWhoeverTakesIt) {
  for (int call = 0; call < 2000; ++call) {
    std::atomic<int> runs[2] = {{0}, {0}};
    split_in_two(2, 2, [&](size_t begin, size_t) { ++runs[begin]; });
    ASSERT_EQ(runs[0].load(), 1) << "call " << call;
    ASSERT_EQ(runs[1].load(), 1) << "call " << call;
  }
}
