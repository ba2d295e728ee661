// sketchfold-cli: the sketchfold pipeline without a window (shared/spec/CLI-AND-REPORT.md).
#include "app/cli/flatten_command.h"
#include "app/cli/run_command.h"

#include <QGuiApplication>

#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

namespace {

const char* kUsage =
    "usage:\n"
    "  sketchfold-cli run PROJECT.sfold -o OUTDIR [--target-vertices N] [--max-iterations K] [--threads T]\n"
    "                    [--time-limit SECONDS] [--quiet]\n"
    "  sketchfold-cli validate PROJECT.sfold\n"
    "  sketchfold-cli flatten MODEL.(obj|ply|off|stl) -o OUTDIR [--optimize] [--quiet]\n"
    "  sketchfold-cli --help | --version\n";

int usageError(const std::string& message) {
  std::cerr << "error: " << message << "\n" << kUsage;
  return 2;
}

bool parseCount(const std::string& text, int min, int& out) {
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || v < min || v > 100000000) return false;
  out = static_cast<int>(v);
  return true;
}

// The PDF writer needs a QGuiApplication (fonts); the CLI never opens a window, so it always
// uses Qt's offscreen platform, whatever the environment says.
template <typename Command>
int withGuiApplication(int argc, char** argv, Command command) {
  qputenv("QT_QPA_PLATFORM", "offscreen");
  QGuiApplication app(argc, argv);
  return command();
}

int flatten(int argc, char** argv, const std::vector<std::string>& args) {
  sf::cli::FlattenArgs flatten;
  for (size_t i = 1; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "-o" || a == "--output") {
      if (i + 1 >= args.size()) return usageError("-o needs an output folder");
      flatten.out_dir = args[++i];
    } else if (a == "--optimize") {
      flatten.optimize = true;
    } else if (a == "--quiet") {
      flatten.quiet = true;
    } else if (!a.empty() && a[0] == '-') {
      return usageError("unknown option '" + a + "'");
    } else if (flatten.model.empty()) {
      flatten.model = a;
    } else {
      return usageError("more than one model file given");
    }
  }
  if (flatten.model.empty()) return usageError("flatten needs a model file");
  if (flatten.out_dir.empty()) return usageError("flatten needs an output folder (-o OUTDIR)");
  return withGuiApplication(argc, argv, [&] { return sf::cli::flattenCommand(flatten); });
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) return usageError("no command given");
  if (args[0] == "--help" || args[0] == "-h") {
    std::cout << kUsage;
    return 0;
  }
  if (args[0] == "--version") {
    std::cout << "sketchfold-cli " << SKETCHFOLD_VERSION << "\n";
    return 0;
  }
  if (args[0] == "validate") {
    if (args.size() != 2) return usageError("validate takes exactly one project file");
    return sf::cli::validateCommand(args[1]);
  }
  if (args[0] == "flatten") return flatten(argc, argv, args);
  if (args[0] != "run") return usageError("unknown command '" + args[0] + "'");

  sf::cli::RunArgs run;
  for (size_t i = 1; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> const std::string* { return i + 1 < args.size() ? &args[++i] : nullptr; };
    if (a == "-o" || a == "--output") {
      const std::string* v = value();
      if (!v) return usageError("-o needs an output folder");
      run.out_dir = *v;
    } else if (a == "--target-vertices") {
      const std::string* v = value();
      if (!v || !parseCount(*v, 4, run.target_vertices)) return usageError("--target-vertices needs a whole number >= 4");
    } else if (a == "--max-iterations") {
      const std::string* v = value();
      if (!v || !parseCount(*v, 0, run.max_iterations)) return usageError("--max-iterations needs a whole number >= 0");
    } else if (a == "--threads") {
      const std::string* v = value();
      if (!v || !parseCount(*v, 1, run.threads)) return usageError("--threads needs a whole number >= 1");
    } else if (a == "--time-limit") {
      const std::string* v = value();
      if (!v || !parseCount(*v, 1, run.time_limit_s)) return usageError("--time-limit needs a whole number of seconds >= 1");
    } else if (a == "--quiet") {
      run.quiet = true;
    } else if (!a.empty() && a[0] == '-') {
      return usageError("unknown option '" + a + "'");
    } else if (run.project.empty()) {
      run.project = a;
    } else {
      return usageError("more than one project file given");
    }
  }
  if (run.project.empty()) return usageError("run needs a project file");
  if (run.out_dir.empty()) return usageError("run needs an output folder (-o OUTDIR)");
  return withGuiApplication(argc, argv, [&] { return sf::cli::runCommand(run); });
}
