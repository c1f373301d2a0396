// The case file's `geometry:` section: curves, loops and cracks of a flat domain, and the
// surface form (surfaces: and patches:) of a model of trimmed patches.
#pragma once

#include "mfp/generator/geometry/geometry.hpp"
#include "mfp/generator/surface_model.hpp"
#include "yaml_util.hpp"

#include <string>
#include <vector>

namespace mfp::io::detail {

// One curve of `curves:` into g; `edge` receives its model edge name (surface patches only;
// nullptr refuses the key).
// polyline: when given, a polyline is left as one line per segment and *polyline says so
// (0 open, 1 closed; -1 for other curves), for the caller to join (read_trim); without it
// the polyline's pieces are made at once.
void read_curve(const YamlReader& y, const YAML::Node& n, const std::string& key, generator::Geometry& g, std::string* edge,
                int* polyline = nullptr);
// A curve id ("-id" reversed) of g.
generator::CurveUse curve_use(const YamlReader& y, const YAML::Node& n, const std::string& key, const generator::Geometry& g);

// curves:, loops: and cracks: under `key` into g (the outer loop first). With
// outer_given, the outer loop is already in g and loops: lists holes only (and may be absent).
void read_trim(const YamlReader& y, const YAML::Node& node, const std::string& key, generator::Geometry& g, std::vector<std::string>* edges,
               bool outer_given);

// geometry: {surfaces: [...], patches: [...]}.
generator::SurfaceModel read_model(const YamlReader& y, const YAML::Node& geometry);

}  // namespace mfp::io::detail
