#pragma once
/// \file error_message.h
/// The message of the project error an action throws, for the bad-input tests.

#include <poinsot/geometry/error.h>

#include <functional>
#include <string>

namespace poinsot::testing {

/// returns the message of the `poinsot::Error` that `action` throws, or "no error" when it
/// returns normally (any other exception propagates and fails the test).
inline std::string error_of(const std::function<void()>& action) {
  try {
    action();
  } catch (const Error& error) {
    return error.what();
  }
  return "no error";
}

}  // namespace poinsot::testing
