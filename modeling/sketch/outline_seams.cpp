#include "sketch/outline_seams.h"

#include "sketch/outline.h"

#include <algorithm>
#include <cmath>

namespace sf {
namespace {

// A point of the seam sampled finer than the tolerance, and the outline it lies on (-1: none).
struct Sample {
  Eigen::Vector2d p;
  bool vertex;  // one of the stroke's own points
  int outline;
};

// Consecutive samples with one label: [begin, end) into the samples.
struct Stretch {
  size_t begin, end;
  int outline;
};

std::vector<Stretch> stretchesOf(const std::vector<Sample>& samples) {
  std::vector<Stretch> out;
  for (size_t i = 0; i < samples.size(); ++i)
    if (out.empty() || out.back().outline != samples[i].outline) out.push_back({i, i + 1, samples[i].outline});
    else out.back().end = i + 1;
  return out;
}

double lengthOf(const std::vector<Sample>& samples, const Stretch& s) {
  double l = 0;
  for (size_t i = s.begin + 1; i < s.end; ++i) l += (samples[i].p - samples[i - 1].p).norm();
  return l;
}

// The outline's segments that lie, for at least half their length, within the tolerance of the
// run's samples.
std::vector<int> coveredSegments(const Stroke& outline, const std::vector<Eigen::Vector2d>& run) {
  constexpr int kProbes = 9;
  std::vector<int> covered;
  for (int k = 0; k < outline.segmentCount(); ++k) {
    const Eigen::Vector2d a = outline.segmentStart(k), b = outline.segmentEnd(k);
    int near = 0;
    for (int j = 0; j < kProbes; ++j)
      if (distanceToPolyline(run, false, a + (b - a) * ((j + 0.5) / kProbes)) <= kSeamOnOutline_mm) ++near;
    if (2 * near >= kProbes) covered.push_back(k);
  }
  return covered;
}

}  // namespace

SeamAlongOutlines seamAlongOutlines(const Sketch& sketch, View view, const Stroke& seam) {
  SeamAlongOutlines out;
  std::vector<Eigen::Vector2d> drawn = seam.points;
  if (seam.closed && !drawn.empty()) drawn.push_back(drawn.front());
  if (seam.type != StrokeType::Seam || drawn.size() < 2) {
    if (drawn.size() >= 2) out.off.push_back(drawn);
    return out;
  }
  const auto& strokes = sketch.view(view).strokes;
  std::vector<int> outlines;
  for (int i = 0; i < static_cast<int>(strokes.size()); ++i)
    if (strokes[i].type == StrokeType::Silhouette && strokes[i].closed && strokes[i].points.size() >= 3) outlines.push_back(i);

  // Samples at most half the tolerance apart, each labelled with the outline it is on.
  std::vector<Sample> samples;
  for (size_t i = 0; i + 1 < drawn.size(); ++i) {
    const Eigen::Vector2d a = drawn[i], b = drawn[i + 1];
    const int steps = std::max(1, static_cast<int>(std::ceil(2 * (b - a).norm() / kSeamOnOutline_mm)));
    for (int k = 0; k < steps; ++k) samples.push_back({a + (b - a) * (static_cast<double>(k) / steps), k == 0, -1});
  }
  if (!seam.closed) samples.push_back({drawn.back(), true, -1});
  for (Sample& s : samples) {
    double best = kSeamOnOutline_mm;
    for (int o : outlines)
      if (const double d = distanceToPolyline(strokes[static_cast<size_t>(o)].points, true, s.p); d <= best) best = d, s.outline = o;
  }
  // A closed seam starts where a stretch does, so that no stretch wraps round its end.
  if (seam.closed) {
    size_t start = 0;
    while (start < samples.size() && samples[start].outline == samples.back().outline) ++start;
    if (start < samples.size()) std::rotate(samples.begin(), samples.begin() + static_cast<std::ptrdiff_t>(start), samples.end());
    Sample closing = samples.front();
    closing.outline = samples.back().outline;
    samples.push_back(closing);
  }
  // Short stretches on an outline are a seam ending on it; short ones off it, between two runs
  // along the same outline, are the hand wavering out of the band; short ones off it at an end
  // are the stroke's tail past the run's end.
  auto relabel = [&](const Stretch& s, int outline) {
    for (size_t i = s.begin; i < s.end; ++i) samples[i].outline = outline;
  };
  for (const Stretch& s : stretchesOf(samples))
    if (s.outline >= 0 && lengthOf(samples, s) < kMinOutlineRun_mm) relabel(s, -1);
  {
    const auto st = stretchesOf(samples);
    const size_t m = st.size();
    for (size_t k = 0; k < m; ++k) {
      if (st[k].outline >= 0 || lengthOf(samples, st[k]) >= kMinOutlineRun_mm || m < 2) continue;
      const bool first = k == 0, last = k + 1 == m;
      if (seam.closed) {  // round the loop: the stretches before the first and after the last wrap
        const Stretch &before = st[(k + m - 1) % m], &after = st[(k + 1) % m];
        if (before.outline >= 0 && before.outline == after.outline) relabel(st[k], before.outline);
      } else if (!first && !last && st[k - 1].outline == st[k + 1].outline) {
        relabel(st[k], st[k - 1].outline);
      } else if (first && !last) {
        relabel(st[k], st[k + 1].outline);
      } else if (last && !first) {
        relabel(st[k], st[k - 1].outline);
      }
    }
  }
  // An open seam runs along the outline from one of its ends; one that comes to the outline in
  // its middle and leaves it again only passes it (a boot's side seam grazing the instep), and is
  // an ordinary seam there. A closed one has no ends: its runs are its own.
  if (!seam.closed) {
    const auto st = stretchesOf(samples);
    for (size_t k = 1; k + 1 < st.size(); ++k)
      if (st[k].outline >= 0) relabel(st[k], -1);
  }
  // A run that covers no segment for half its length (a short stretch along a long straight
  // side) cuts no wall: it is an ordinary seam there.
  auto runPoints = [&](const std::vector<Stretch>& st, size_t k) {
    std::vector<Eigen::Vector2d> run;
    for (size_t i = st[k].begin; i < st[k].end; ++i) run.push_back(samples[i].p);
    if (k + 1 < st.size()) run.push_back(samples[st[k].end].p);
    return run;
  };
  std::vector<std::vector<int>> covered;
  std::vector<Stretch> stretches;
  for (bool changed = true; changed;) {
    changed = false;
    stretches = stretchesOf(samples);
    covered.assign(stretches.size(), {});
    for (size_t k = 0; k < stretches.size(); ++k) {
      if (stretches[k].outline < 0) continue;
      covered[k] = coveredSegments(strokes[static_cast<size_t>(stretches[k].outline)], runPoints(stretches, k));
      if (covered[k].empty()) relabel(stretches[k], -1), changed = true;
    }
  }
  for (size_t k = 0; k < stretches.size(); ++k) {
    const Stretch& s = stretches[k];
    if (s.outline >= 0) {
      out.runs.push_back({s.outline, covered[k]});
      continue;
    }
    // Off the outline: the stroke's own points, from the last point of the run before to the
    // first of the run after.
    std::vector<Eigen::Vector2d> part;
    const size_t from = k > 0 ? s.begin - 1 : s.begin, to = k + 1 < stretches.size() ? s.end : s.end - 1;
    for (size_t i = from; i <= to; ++i)
      if (i == from || i == to || samples[i].vertex) part.push_back(samples[i].p);
    if (part.size() >= 2) out.off.push_back(std::move(part));
  }
  if (out.runs.empty()) out.off = {drawn};
  return out;
}

bool isOutlineSeam(const Sketch& sketch, View view, const Stroke& s) {
  return s.type == StrokeType::Seam && seamAlongOutlines(sketch, view, s).alongOutline();
}

}  // namespace sf
