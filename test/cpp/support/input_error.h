#pragma once
// Expecting cm::InputError with a message that names what it should.
#include <gtest/gtest.h>

#include <initializer_list>
#include <string>

#include "core/input_error.h"

namespace cm::test {

// Runs f, expects cm::InputError whose message contains every one of `parts`.
template <class F>
void expect_input_error(F f, std::initializer_list<const char*> parts) {
  try {
    f();
    ADD_FAILURE() << "expected cm::InputError";
  } catch (const cm::InputError& e) {
    const std::string msg = e.what();
    for (const char* p : parts)
      EXPECT_NE(msg.find(p), std::string::npos) << "message '" << msg << "' lacks '" << p << "'";
  }
}

}  // namespace cm::test
