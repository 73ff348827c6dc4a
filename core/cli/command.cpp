#include "core/cli/command.h"

#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/base/file_util.h"

namespace choros::cli {
namespace {

std::vector<Command>& Registry() {
  static std::vector<Command> commands;
  return commands;
}

std::atomic<bool> g_cancel{false};

// SIGTERM, SIGHUP and a second Ctrl-C: the temporary files of writes in progress are removed and
// the process dies of the signal (its exit status says so); the files being replaced stay as they
// were.
extern "C" void OnTerminate(int signal_number) {
  RemovePendingTemporaryFiles();
  std::signal(signal_number, SIG_DFL);
  std::raise(signal_number);
}

// The first Ctrl-C cancels: every TaskContext stops at its next poll, writes included.
extern "C" void OnInterrupt(int signal_number) {
  if (g_cancel.exchange(true)) OnTerminate(signal_number);
}

}  // namespace

bool RegisterCommand(Command command) {
  Registry().push_back(std::move(command));
  return true;
}

const std::atomic<bool>& CancelFlag() { return g_cancel; }

std::string JsonText(const nlohmann::json& value) {
  return value.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
}

int ReportError(const Error& error) {
  if (IsCancelledError(error)) {
    std::cerr << "cancelled\n";
    return 130;
  }
  std::string text = error.Format();
  if (!error.file.empty()) {
    // FILE:LINE:COL: error: message (the compiler style editors and terminals recognise).
    const std::string located =
        error.file + (error.line > 0 ? ":" + std::to_string(error.line) : "") +
        (error.line > 0 && error.column > 0 ? ":" + std::to_string(error.column) : "");
    text = located + ": error: " + error.message;
  } else {
    text = "error: " + error.message;
  }
  std::cerr << text << '\n';
  return kExitBadInput;
}

int RunCli(int argc, const char* const* argv) {
  CLI::App app{"choros-cli: segment periodic dances and synthesise new ones from motion capture"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "choros-cli 0.1.0");
  std::vector<std::function<int()>> runners;
  std::vector<CLI::App*> subs;
  auto& registry = Registry();
  std::sort(registry.begin(), registry.end(),
            [](const Command& a, const Command& b) { return a.name < b.name; });
  for (const Command& command : registry) {
    CLI::App* sub = app.add_subcommand(command.name, command.description);
    runners.push_back(command.setup(*sub));
    subs.push_back(sub);
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitUsage;
  }
  g_cancel.store(false);
  std::signal(SIGINT, OnInterrupt);
  std::signal(SIGTERM, OnTerminate);
  std::signal(SIGHUP, OnTerminate);
  for (size_t i = 0; i < subs.size(); ++i) {
    if (subs[i]->parsed()) return runners[i]();
  }
  return kExitUsage;
}

ConsoleProgress::ConsoleProgress(std::string label, bool force)
    : label_(std::move(label)), enabled_(force || ::isatty(STDERR_FILENO) != 0) {}

ConsoleProgress::~ConsoleProgress() { Finish(); }

TaskContext ConsoleProgress::context() {
  return TaskContext(&g_cancel, [this](double f) { Draw(f); });
}

void ConsoleProgress::Draw(double fraction) {
  if (!enabled_ || finished_) return;
  const int percent = static_cast<int>(std::clamp(fraction, 0.0, 1.0) * 100.0);
  if (percent == last_percent_) return;
  last_percent_ = percent;
  constexpr int kWidth = 30;
  const int filled = percent * kWidth / 100;
  std::fprintf(stderr, "\r%s [%s%s] %3d%%", label_.c_str(),
               std::string(static_cast<size_t>(filled), '#').c_str(),
               std::string(static_cast<size_t>(kWidth - filled), '.').c_str(), percent);
  std::fflush(stderr);
}

void ConsoleProgress::Finish() {
  if (enabled_ && !finished_ && last_percent_ >= 0) std::fprintf(stderr, "\n");
  finished_ = true;
}

}  // namespace choros::cli
