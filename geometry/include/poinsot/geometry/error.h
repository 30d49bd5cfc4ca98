#pragma once
/// \file error.h
/// The one project exception type. Library code throws `Error` for bad input (a malformed
/// file, a zero normal, a non-simple polygon ...); the message is one line naming the problem
/// and where it is. Expected outcomes (an infeasible LP, a ray that misses) are return values.

#include <stdexcept>
#include <string>

namespace poinsot {

/// Bad input: the message names the problem and its location ("contact 3: zero normal").
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace poinsot
