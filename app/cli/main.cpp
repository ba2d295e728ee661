// sketchfold-cli: the sketchfold pipeline without a window (README, "Command line"; docs/report.md).
#include "app/cli/flatten_command.h"
#include "app/cli/run_command.h"
#include "mesh/quiet_openmesh.h"
#include "pipeline/memory_use.h"

#include <QGuiApplication>

#include <cstdio>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

namespace {

const char* kUsage =
    "usage:\n"
    "  sketchfold-cli run PROJECT.sfold -o OUTDIR [--target-vertices N] [--max-iterations K] [--threads T]\n"
    "                    [--time-limit SECONDS] [--memory-limit MB] [--polish] [--refine]\n"
    "                    [--slit-notches]\n"
    "                    [--suggest-seams | --auto-seams] [--quiet]\n"
    "  sketchfold-cli validate PROJECT.sfold\n"
    "  sketchfold-cli flatten MODEL.(obj|ply|off|stl) -o OUTDIR [--optimize] [--suggest-seams | --auto-seams] [--quiet]\n"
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
// uses Qt's offscreen platform, whatever the environment says. What Qt says of its own state
// (QStandardPaths on a server without XDG_RUNTIME_DIR) is not the user's business: the CLI's
// output is its own diagnostics, so only a fatal message gets through.
template <typename Command>
int withGuiApplication(int argc, char** argv, Command command) {
  qputenv("QT_QPA_PLATFORM", "offscreen");
  qInstallMessageHandler([](QtMsgType type, const QMessageLogContext&, const QString& message) {
    if (type == QtFatalMsg) std::fprintf(stderr, "%s\n", qPrintable(message));
  });
  QGuiApplication app(argc, argv);
  return command();
}

// What `run` and `flatten` share: one input file (`what`: "project", "model"), -o OUTDIR and
// --quiet. `option` takes the command's own options: given the index of one, it reads it (and
// its value, advancing the index), returns false if it is not one of them, and sets `error`
// when its value is bad. Returns the usage error, or "" when the arguments are good.
struct FileCommandArgs {
  std::string input, out_dir;
  bool quiet = false;
};
using OptionParser = std::function<bool(size_t& i, std::string& error)>;
std::string parseFileCommand(const std::vector<std::string>& args, const std::string& what, FileCommandArgs& out, const OptionParser& option) {
  for (size_t i = 1; i < args.size(); ++i) {
    const std::string& a = args[i];
    std::string error;
    if (a == "-o" || a == "--output") {
      if (i + 1 >= args.size()) return "-o needs an output folder";
      out.out_dir = args[++i];
    } else if (a == "--quiet") {
      out.quiet = true;
    } else if (option(i, error)) {
      if (!error.empty()) return error;
    } else if (!a.empty() && a[0] == '-') {
      return "unknown option '" + a + "'";
    } else if (out.input.empty()) {
      out.input = a;
    } else {
      return "more than one " + what + " file given";
    }
  }
  if (out.input.empty()) return args[0] + " needs a " + what + " file";
  if (out.out_dir.empty()) return args[0] + " needs an output folder (-o OUTDIR)";
  return "";
}

int flatten(int argc, char** argv, const std::vector<std::string>& args) {
  sf::cli::FlattenArgs flatten;
  FileCommandArgs common;
  const std::string error = parseFileCommand(args, "model", common, [&](size_t& i, std::string&) {
    if (args[i] == "--optimize") return flatten.optimize = true;
    if (args[i] == "--suggest-seams") return flatten.suggest_seams = true;
    if (args[i] == "--auto-seams") return flatten.auto_seams = true;
    return false;
  });
  if (!error.empty()) return usageError(error);
  flatten.model = common.input;
  flatten.out_dir = common.out_dir;
  flatten.quiet = common.quiet;
  return withGuiApplication(argc, argv, [&] { return sf::cli::flattenCommand(flatten); });
}

int run(int argc, char** argv, const std::vector<std::string>& args) {
  sf::cli::RunArgs run;
  FileCommandArgs common;
  // --target-vertices N and the like: a whole number of at least `min`.
  auto count = [&](size_t& i, const char* name, int min, int& out, const std::string& needs, std::string& error) {
    if (args[i] != name) return false;
    if (i + 1 >= args.size() || !parseCount(args[++i], min, out)) error = std::string(name) + " needs " + needs;
    return true;
  };
  const std::string error = parseFileCommand(args, "project", common, [&](size_t& i, std::string& e) {
    if (args[i] == "--polish") return run.polish = true;
    if (args[i] == "--refine") return run.refine = true;
    if (args[i] == "--slit-notches") return run.slit_notches = true;
    if (args[i] == "--suggest-seams") return run.suggest_seams = true;
    if (args[i] == "--auto-seams") return run.auto_seams = true;
    return count(i, "--target-vertices", 4, run.target_vertices, "a whole number >= 4", e) ||
           count(i, "--max-iterations", 0, run.max_iterations, "a whole number >= 0", e) ||
           count(i, "--threads", 1, run.threads, "a whole number >= 1", e) ||
           count(i, "--time-limit", 1, run.time_limit_s, "a whole number of seconds >= 1", e) ||
           count(i, "--memory-limit", 64, run.memory_limit_mb, "a whole number of MB >= 64", e);
  });
  if (!error.empty()) return usageError(error);
  run.project = common.input;
  run.out_dir = common.out_dir;
  run.quiet = common.quiet;
  return withGuiApplication(argc, argv, [&] { return sf::cli::runCommand(run); });
}

}  // namespace

int main(int argc, char** argv) {
  sf::keepFreedMemoryForReuse();
  sf::silenceOpenMesh();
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
  if (args[0] == "run") return run(argc, argv, args);
  return usageError("unknown command '" + args[0] + "'");
}
