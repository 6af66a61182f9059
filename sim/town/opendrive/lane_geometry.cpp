#include "sim/town/opendrive/lane_geometry.h"

#include <algorithm>
#include <cmath>

#include "core/polyline.h"

namespace jointsim::sim::opendrive {
namespace {

using Eigen::Vector2d;

struct Station {
  double s;
  RefPoint ref;
  std::vector<LaneSpan> spans;
};

Station StationAt(const Road& road, size_t k, double s) {
  return {s, ReferencePoint(road, s), LaneSpansAt(road, k, s)};
}

/// The largest distance of a lane centre or border at the middle station from its chord.
double ChordError(const Station& a, const Station& m, const Station& b) {
  double worst = core::PointSegmentDistance(m.ref.p, a.ref.p, b.ref.p);
  for (size_t i = 0; i < m.spans.size(); ++i) {
    for (const double share : {0.5, 1.0}) {  // centre and outer border
      const auto t = [&](const Station& st) {
        const LaneSpan& span = st.spans[i];
        return span.inner_t_m + share * (span.outer_t_m - span.inner_t_m);
      };
      worst = std::max(
          worst, core::PointSegmentDistance(OffsetPoint(m.ref, t(m)), OffsetPoint(a.ref, t(a)),
                                            OffsetPoint(b.ref, t(b))));
    }
  }
  return worst;
}

void Refine(const Road& road, size_t k, const Station& a, const Station& b, double tolerance,
            int depth, std::vector<Station>* out) {
  const Station m = StationAt(road, k, 0.5 * (a.s + b.s));
  if (depth < 12 && ChordError(a, m, b) > tolerance) {
    Refine(road, k, a, m, tolerance, depth + 1, out);
    Refine(road, k, m, b, tolerance, depth + 1, out);
    return;
  }
  out->push_back(b);
}

}  // namespace

std::vector<LaneSpan> LaneSpansAt(const Road& road, size_t k, double s) {
  const LaneSection& section = road.sections[k];
  const double ds = s - section.s;
  const double t0 = PiecewiseAt(road.lane_offset, s);
  std::vector<const LaneRecord*> right, left;
  for (const LaneRecord& lane : section.lanes) {
    if (lane.id < 0) right.push_back(&lane);
    if (lane.id > 0) left.push_back(&lane);
  }
  std::sort(right.begin(), right.end(), [](auto* a, auto* b) { return a->id > b->id; });
  std::sort(left.begin(), left.end(), [](auto* a, auto* b) { return a->id < b->id; });
  std::vector<LaneSpan> spans;
  for (const auto* side : {&right, &left}) {
    const double sign = side == &right ? -1.0 : 1.0;
    double inner = t0;
    for (const LaneRecord* lane : *side) {
      double outer = inner;
      if (!lane->widths.empty()) {
        outer = inner + sign * std::max(0.0, PiecewiseAt(lane->widths, ds));
      } else if (!lane->borders.empty()) {
        outer = t0 + sign * PiecewiseAt(lane->borders, ds);
      }
      spans.push_back({lane->id, lane->type, inner, outer});
      inner = outer;
    }
  }
  return spans;
}

SectionSamples SampleSection(const Road& road, size_t k, const SamplingConfig& config) {
  const double s0 = road.sections[k].s;
  const double s1 = std::max(s0, road.SectionEnd(k));
  std::vector<double> breaks = {s0, s1};
  for (const Geometry& g : road.geometries) breaks.push_back(g.s);
  for (const Cubic& c : road.lane_offset) breaks.push_back(c.s0);
  for (const LaneRecord& lane : road.sections[k].lanes) {
    for (const Cubic& w : lane.widths) breaks.push_back(s0 + w.s0);
  }
  breaks.erase(
      std::remove_if(breaks.begin(), breaks.end(), [&](double s) { return s < s0 || s > s1; }),
      breaks.end());
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(
      std::unique(breaks.begin(), breaks.end(), [](double a, double b) { return b - a < 1e-6; }),
      breaks.end());
  if (breaks.back() < s1 - 1e-9) breaks.back() = s1;
  std::vector<Station> stations = {StationAt(road, k, breaks.front())};
  for (size_t i = 0; i + 1 < breaks.size(); ++i) {
    const double length = breaks[i + 1] - breaks[i];
    const int pieces = std::max(1, static_cast<int>(std::ceil(length / config.max_step_m - 1e-9)));
    for (int j = 1; j <= pieces; ++j) {
      const double s = j == pieces ? breaks[i + 1] : breaks[i] + length * j / pieces;
      const Station b = StationAt(road, k, s);
      const Station a = stations.back();
      Refine(road, k, a, b, config.chord_error_m, 0, &stations);
    }
  }
  SectionSamples out;
  for (Station& st : stations) {
    out.s.push_back(st.s);
    out.ref.push_back(st.ref);
    out.z_m.push_back(PiecewiseAt(road.elevation, st.s));
    out.spans.push_back(std::move(st.spans));
  }
  return out;
}

}  // namespace jointsim::sim::opendrive
