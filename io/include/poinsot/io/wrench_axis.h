#pragma once
/// \file wrench_axis.h
/// Forwarding header: the central axis of a wrench now lives in geometry
/// (<poinsot/geometry/wrench_axis.h>). Kept only because io/src/verdict_json.cpp still
/// includes this path; delete it once that file includes the geometry header.

#include <poinsot/geometry/wrench_axis.h>
