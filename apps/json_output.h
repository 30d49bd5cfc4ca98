#pragma once
/// \file json_output.h
/// Small JSON builders the commands share for their results (nlohmann::json).

#include <poinsot/geometry/types.h>

#include <nlohmann/json.hpp>

#include <cmath>

namespace poinsot::apps {

/// returns [x, y] / [x, y, z].
inline nlohmann::json vector_json(const Vector2& v) { return nlohmann::json::array({v.x(), v.y()}); }
inline nlohmann::json vector_json(const Vector3& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }

/// returns the number, or null when it is not finite (JSON has no infinity or NaN).
inline nlohmann::json number_or_null(double value) { return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(); }

}  // namespace poinsot::apps
