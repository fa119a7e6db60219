#pragma once
// The message of the cm::InputError that f throws ("" when it throws none), for tests that check
// what a message names.
#include <functional>
#include <string>

#include "core/input_error.h"

namespace cm::test {

inline std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace cm::test
