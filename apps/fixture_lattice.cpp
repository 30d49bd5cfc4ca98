/// \file fixture_lattice.cpp
/// `poinsot fixture lattice SHAPE --pitch H --radius R`: every modular fixture of a polygonal
/// part on a lattice plate (SPEC 11, Brost & Goldberg 1996; closure/modular_fixture.h), as
/// one JSON document on stdout (a progress line on stderr when it is a terminal), and an SVG of
/// the best ones on the plate. Bad input (exit 2)
/// prints and writes nothing.

#include "command_registry.h"
#include "json_output.h"
#include "options.h"
#include "progress.h"

#include <poinsot/closure/modular_fixture.h>
#include <poinsot/geometry/error.h>
#include <poinsot/geometry/polygon.h>
#include <poinsot/io/atomic_file.h>
#include <poinsot/io/json_text.h>
#include <poinsot/io/outline.h>
#include <poinsot/io/svg.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace poinsot::apps {
namespace {

struct Lattice_arguments {
  std::string shape;
  double pitch = 0.0;
  double radius = 0.0;
  std::string plate = "20,20";
  double stroke = -1.0;
  std::size_t top = 0;
  std::size_t drawn = 4;
  std::string svg;
  int threads = 0;
};

std::vector<Vector2> placed_polygon(const std::vector<Vector2>& polygon, const Lattice_fixture& fixture) {
  const double c = std::cos(fixture.rotation), s = std::sin(fixture.rotation);
  std::vector<Vector2> placed;
  for (const Vector2& v : polygon) placed.push_back(Vector2(c * v.x() - s * v.y(), s * v.x() + c * v.y()) + fixture.translation);
  return placed;
}

/// Writes the fixtures as JSON text straight into a buffer flushed to a stream (a quarter of a
/// million fixtures are half a gigabyte of text: as a JSON document they took 5 GB and a
/// minute), laid out as nlohmann::json dumps the same objects (keys in sorted order), numbers
/// as the shortest digits that read back as the same doubles (`append_json_number`).
class Fixture_json_writer {
 public:
  Fixture_json_writer(std::ostream& out, const std::vector<Vector2>& polygon) : m_out(out), m_polygon(polygon) {}

  /// writes the fixture (with a separating comma after the first).
  void write(const Lattice_fixture& fixture) {
    if (m_count++ > 0) m_text += ',';
    m_text += "{\"clamp\":{\"base\":";
    point(fixture.clamp.base);
    m_text += ",\"center\":";
    vector(fixture.clamp.center);
    m_text += ",\"direction\":";
    point(fixture.clamp.direction);
    m_text += ",\"extension\":";
    append_json_number(m_text, fixture.clamp.extension);
    m_text += "},\"contacts\":[";
    for (int k = 0; k < 4; ++k) {
      const Lattice_contact& c = fixture.contacts[k];
      if (k > 0) m_text += ',';
      m_text += "{\"edge\":" + std::to_string(c.edge) + ",\"edge_parameter\":";
      append_json_number(m_text, c.edge_parameter);
      m_text += ",\"normal\":";
      vector(c.normal);
      m_text += ",\"point\":";
      vector(c.point);
      m_text += k < 3 ? ",\"role\":\"locator\"}" : ",\"role\":\"clamp\"}";
    }
    m_text += "],\"locators\":[";
    for (int k = 0; k < 3; ++k) {
      if (k > 0) m_text += ',';
      point(fixture.locators[k]);
    }
    m_text += "],\"placements\":" + std::to_string(fixture.placements) + ",\"pose\":{\"rotation\":";
    append_json_number(m_text, fixture.rotation);
    m_text += ",\"translation\":";
    vector(fixture.translation);
    m_text += "},\"problem\":";
    problem(fixture);
    m_text += ",\"quality\":";
    append_json_number(m_text, fixture.quality);
    m_text += '}';
    if (m_text.size() > (1u << 20)) flush();
  }

  void flush() {
    m_out.write(m_text.data(), static_cast<std::streamsize>(m_text.size()));
    m_text.clear();
  }

 private:
  void point(const Lattice_point& p) { m_text += '[' + std::to_string(p.i) + ',' + std::to_string(p.j) + ']'; }
  void vector(const Vector2& v) {
    m_text += '[';
    append_json_number(m_text, v.x());
    m_text += ',';
    append_json_number(m_text, v.y());
    m_text += ']';
  }
  /// the fixture's contacts as a grasp problem that `check2d` accepts (mu 0, the part's
  /// polygon in its placement, the centroid as origin).
  void problem(const Lattice_fixture& fixture) {
    m_text += "{\"contacts\":[";
    for (std::size_t k = 0; k < fixture.grasp.contacts.size(); ++k) {
      if (k > 0) m_text += ',';
      m_text += "{\"normal\":";
      vector(fixture.grasp.contacts[k].normal);
      m_text += ",\"point\":";
      vector(fixture.grasp.contacts[k].point);
      m_text += '}';
    }
    m_text += "],\"dimension\":2,\"mu\":0.0,\"object\":{\"polygon\":[";
    const std::vector<Vector2> placed = placed_polygon(m_polygon, fixture);
    for (std::size_t k = 0; k < placed.size(); ++k) {
      if (k > 0) m_text += ',';
      vector(placed[k]);
    }
    m_text += "]},\"origin\":";
    vector(fixture.grasp.origin);
    m_text += ",\"r_max\":";
    append_json_number(m_text, fixture.grasp.r_max);
    m_text += '}';
  }

  std::ostream& m_out;
  const std::vector<Vector2>& m_polygon;
  std::string m_text;
  std::size_t m_count = 0;
};

std::string lattice_svg(const std::vector<Vector2>& polygon, const Lattice_fixture_result& result,
                        const Lattice_fixture_options& options, std::size_t drawn) {
  const double h = options.pitch;
  Bounding_box_2 box;
  box.extend(Vector2(-h, -h));
  box.extend(Vector2((options.plate_width + 1) * h, (options.plate_height + 1) * h));
  Svg_canvas svg(box, 720.0, 30.0);
  svg.set_title("poinsot fixture lattice");
  svg.begin_group("plate");
  const std::vector<Vector2> plate = {Vector2(0, 0), Vector2(options.plate_width * h, 0),
                                      Vector2(options.plate_width * h, options.plate_height * h),
                                      Vector2(0, options.plate_height * h)};
  svg.polygon(plate, filled("#eeeeee", 1.0, 1.0));
  for (int i = 0; i <= options.plate_width; ++i)
    for (int j = 0; j <= options.plate_height; ++j) svg.marker(Vector2(i * h, j * h), 1.0, filled("#999999"));
  svg.end_group();
  const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};
  for (std::size_t k = 0; k < std::min(drawn, result.fixtures.size()); ++k) {
    const Lattice_fixture& fixture = result.fixtures[k];
    const std::string colour = colours[k % 6];
    svg.begin_group("fixture", "fixture " + std::to_string(k) + ", quality " + std::to_string(fixture.quality));
    svg.polygon(placed_polygon(polygon, fixture), stroked(colour, 1.5));
    const double r = std::max(options.locator_radius, 0.08 * h);
    for (const Lattice_point& p : fixture.locators) svg.circle(Vector2(p.i * h, p.j * h), r, filled(colour, 0.8));
    const Vector2 base(fixture.clamp.base.i * h, fixture.clamp.base.j * h);
    svg.line(base, fixture.clamp.center, stroked(colour, 3.0));
    svg.circle(fixture.clamp.center, r, filled("white", 1.0, 2.0));
    svg.text(fixture.clamp.center, "clamp " + std::to_string(k), text_style(10.0, colour, "middle"), Vector2(0, -8));
    svg.end_group();
  }
  return svg.str();
}

int run_fixture_lattice(const Lattice_arguments& arguments) {
  if (!arguments.svg.empty()) check_output_path(arguments.svg);
  const std::vector<double> plate = numbers_from_text(arguments.plate, "--plate");
  if (plate.size() != 2 || plate[0] != std::floor(plate[0]) || plate[1] != std::floor(plate[1]) || plate[0] < 1 ||
      plate[1] < 1 || plate[0] > 100000 || plate[1] > 100000)
    throw Error("--plate: give W,H, two whole numbers of pitches from 1 to 100000");
  if (!(arguments.pitch > 0.0) || !std::isfinite(arguments.pitch)) throw Error("--pitch: must be finite and > 0");
  if (!(arguments.radius >= 0.0) || !std::isfinite(arguments.radius)) throw Error("--radius: must be finite and >= 0");
  if (!std::isfinite(arguments.stroke) || (arguments.stroke < 0.0 && arguments.stroke != -1.0))
    throw Error("--clamp-stroke: must be finite and >= 0");
  const Outline outline = read_outline(arguments.shape);
  if (!outline.polygonal()) throw Error(arguments.shape + ": the outline has curved pieces; lattice fixtures need a polygon");
  std::vector<Vector2> polygon;
  try {
    polygon = Polygon_2(outline.vertices()).vertices();
  } catch (const Error& error) {
    throw Error(arguments.shape + ": " + error.what());
  }

  Lattice_fixture_options options;
  options.pitch = arguments.pitch;
  options.locator_radius = arguments.radius;
  options.plate_width = static_cast<int>(plate[0]);
  options.plate_height = static_cast<int>(plate[1]);
  options.clamp_stroke = arguments.stroke;
  options.top = arguments.top;
  options.threads = arguments.threads;
  Progress progress("fixture lattice: triples of edges", 0);
  options.progress = [&](std::size_t done, std::size_t total) {
    progress.set_total(static_cast<long long>(total));
    progress.update(static_cast<long long>(done));
  };
  const Lattice_fixture_result result = enumerate_lattice_fixtures(polygon, options);
  progress.finish();

  const Lattice_fixture_statistics& s = result.statistics;
  const nlohmann::json report = {
      {"shape", arguments.shape},
      {"pitch", options.pitch},
      {"radius", options.locator_radius},
      {"plate", {options.plate_width, options.plate_height}},
      {"clamp_stroke", options.clamp_stroke < 0 ? options.pitch : options.clamp_stroke},
      {"polygon", [&] {
         nlohmann::json p = nlohmann::json::array();
         for (const Vector2& v : polygon) p.push_back(vector_json(v));
         return p;
       }()},
      {"quality_measure", "r_ball_l1 of the four unit frictionless wrenches about the centroid (larger is better)"},
      {"count", result.count},
      {"reported", result.fixtures.size()},
      {"statistics",
       {{"edge_triples", s.edge_triples}, {"locator_triples", s.locator_triples}, {"poses", s.poses},
        {"interval_poses", s.interval_poses}, {"exact_poses", s.exact_poses}, {"located_poses", s.located_poses},
        {"clamp_candidates", s.clamp_candidates},
        {"degenerate_families", s.degenerate_families}, {"off_plate", s.off_plate}}},
      {"fixtures", nlohmann::json::array()}};
  if (!arguments.svg.empty()) write_file_atomically(arguments.svg, lattice_svg(polygon, result, options, arguments.drawn));
  // the report with its fixtures written in place of the empty array
  const std::string text = report.dump();
  const std::string empty_fixtures = "\"fixtures\":[]";
  const std::size_t split = text.find(empty_fixtures) + empty_fixtures.size() - 1;
  std::cout.write(text.data(), static_cast<std::streamsize>(split));
  Fixture_json_writer writer(std::cout, polygon);
  for (const Lattice_fixture& fixture : result.fixtures) writer.write(fixture);
  writer.flush();
  std::cout << text.substr(split) << '\n' << std::flush;
  return 0;
}

const Command_registration registration(
    "fixture", "lattice",
    "every modular fixture (3 locators, 1 clamp, form closure) of a polygonal part on a lattice plate (Brost-Goldberg)",
    [](CLI::App& command) {
      auto arguments = std::make_shared<Lattice_arguments>();
      command.add_option("shape", arguments->shape, "the part's outline: .json polygon, .dxf or .svg")->required();
      command.add_option("--pitch", arguments->pitch, "lattice pitch h (the outline's units), > 0")->required();
      command.add_option("--radius", arguments->radius, "locator and plunger radius r, >= 0")->required();
      command.add_option("--plate", arguments->plate, "plate size W,H in pitches (holes 0..W x 0..H; default 20,20)");
      command.add_option("--clamp-stroke", arguments->stroke, "plunger stroke (default: the pitch), >= 0");
      add_integer_option(command, "--top", arguments->top, std::size_t{0}, std::size_t{1000000},
                         "report the best K fixtures (0, the default: all)");
      add_integer_option(command, "--draw", arguments->drawn, std::size_t{0}, std::size_t{64},
                         "how many of the best fixtures the SVG shows (default 4)");
      command.add_option("--svg", arguments->svg, "draw the best fixtures on the plate to OUT.svg")->check(non_empty_path());
      add_threads_option(command, arguments->threads);
      command.footer(
          "Output: one JSON object: count, statistics, and fixtures best first, each with its locator holes (lattice "
          "coordinates), clamp (base hole, push direction, extension, plunger centre), part pose, contacts, placements "
          "(lattice translations on the plate), quality and problem (check2d accepts it). Exit 2 for bad input.");
      return [arguments] { return run_fixture_lattice(*arguments); };
    });

}  // namespace
}  // namespace poinsot::apps
