#pragma once
/// \file test_hands.h
/// The hands built in code (geometry/coded_hands.h) under the tests' namespace.

#include <poinsot/geometry/coded_hands.h>

namespace poinsot::testing {
using namespace coded_hands;
}  // namespace poinsot::testing
