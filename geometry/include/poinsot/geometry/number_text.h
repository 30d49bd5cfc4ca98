#pragma once
/// \file number_text.h
/// Numbers in the sentences poinsot writes for a designer (certificates, picture captions).

#include <string>

namespace poinsot {

/// returns `value` with at most 4 significant digits (printf's "%.4g": "0.3333", "1e-06",
/// "-2"), the form of every number in poinsot's sentences. Not for data: JSON fields keep
/// full precision.
[[nodiscard]] std::string short_number(double value);

}  // namespace poinsot
