// Shared by the test suites: the example projects and small sketches built in code.
#pragma once

#include "io/project_file.h"
#include "pipeline/pipeline.h"

#include <QtTest/QtTest>

#include <cstdio>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace sf::test {

inline const std::vector<std::string>& exampleNames() {
  static const std::vector<std::string> names{"cylinder", "box", "boot", "doctor-bag", "purse", "tote", "duffel"};
  return names;
}

inline std::string examplePath(const std::string& name) {
  return std::string(SKETCHFOLD_EXAMPLES) + "/" + name + "/" + name + ".sfold";
}

// An example's sketch, or nullopt with why it could not be loaded (the loader's first error).
inline std::optional<Sketch> readExample(const std::string& name, std::string& why) {
  io::LoadResult r = io::readProject(examplePath(name));
  if (!r.project) {
    why = "cannot load example " + name + ": " + (r.diag.errors.empty() ? "" : r.diag.errors[0].message);
    return std::nullopt;
  }
  return std::move(r.project->sketch);
}

// For the benchmarks (no test is running to fail): an example's sketch, or nullopt after a
// message on stderr.
inline std::optional<Sketch> readExample(const std::string& name) {
  std::string why;
  auto sketch = readExample(name, why);
  if (!sketch) std::fprintf(stderr, "%s\n", why.c_str());
  return sketch;
}

// Loads an example or fails the current test with the loader's first error.
inline Sketch loadExample(const std::string& name) {
  std::string why;
  auto sketch = readExample(name, why);
  if (!sketch) {
    QTest::qFail(why.c_str(), __FILE__, __LINE__);
    return {};
  }
  return std::move(*sketch);
}

// A project in tests/data (path relative to it), or fails the current test with the loader's
// first error.
inline Sketch loadTestProject(const std::string& path) {
  io::LoadResult r = io::readProject(std::string(SKETCHFOLD_TEST_DATA) + "/" + path);
  if (!r.project) {
    QTest::qFail(("cannot load " + path + ": " + (r.diag.errors.empty() ? "" : r.diag.errors[0].message)).c_str(), __FILE__, __LINE__);
    return {};
  }
  return std::move(r.project->sketch);
}

// A project in tests/data/regression: designs from the corpus, the app or the fuzzer that once
// failed.
inline Sketch loadRegression(const std::string& file) { return loadTestProject("regression/" + file); }

// The pipeline's result for an example, computed once per test process (default options, or
// up to the draft model only).
inline const PipelineResult& exampleResult(const std::string& name, bool initialize_only = false) {
  static std::map<std::pair<std::string, bool>, PipelineResult> cache;
  auto it = cache.find({name, initialize_only});
  if (it == cache.end()) {
    PipelineOptions options;
    options.initialize_only = initialize_only;
    it = cache.emplace(std::make_pair(name, initialize_only), runPipeline(loadExample(name), options)).first;
  }
  return it->second;
}

inline Stroke makeStroke(const std::string& id, StrokeType type, std::vector<Eigen::Vector2d> points, bool closed) {
  Stroke s;
  s.id = id;
  s.type = type;
  s.points = std::move(points);
  s.closed = closed;
  return s;
}

inline std::vector<Eigen::Vector2d> rectangle(double u0, double v0, double u1, double v1) {
  return {{u0, v0}, {u1, v0}, {u1, v1}, {u0, v1}};
}

// Adds open strokes "f-<name>" (front view) and "s-<name>" (side view) of `type`, paired.
inline void addFrontSidePair(Sketch& s, StrokeType type, const std::string& name, std::vector<Eigen::Vector2d> front,
                             std::vector<Eigen::Vector2d> side) {
  s.view(View::Front).strokes.push_back(makeStroke("f-" + name, type, std::move(front), false));
  s.view(View::Side).strokes.push_back(makeStroke("s-" + name, type, std::move(side), false));
  s.view(View::Front).strokes.back().pair = "s-" + name;
  s.view(View::Side).strokes.back().pair = "f-" + name;
}

// An axis-aligned box [-w, w] x [-d, d] x [0, h] drawn in all three views.
inline Sketch boxSketch(double w, double d, double h) {
  Sketch s;
  s.view(View::Front).present = s.view(View::Side).present = s.view(View::Top).present = true;
  s.view(View::Front).strokes.push_back(makeStroke("f-sil", StrokeType::Silhouette, rectangle(-w, 0, w, h), true));
  s.view(View::Side).strokes.push_back(makeStroke("s-sil", StrokeType::Silhouette, rectangle(-d, 0, d, h), true));
  s.view(View::Top).strokes.push_back(makeStroke("t-sil", StrokeType::Silhouette, rectangle(-w, -d, w, d), true));
  return s;
}

inline bool relativelyEqual(double a, double b, double rel) { return std::abs(a - b) <= rel * std::max(std::abs(a), std::abs(b)); }

}  // namespace sf::test
