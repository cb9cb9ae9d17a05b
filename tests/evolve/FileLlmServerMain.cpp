// file_llm_server: an OpenAI-compatible chat-completions endpoint on
// 127.0.0.1 whose answers come from files (see FileAnswerer.h), for runs of
// `ails evolve` where someone outside plays the model, and for tests.
//   file_llm_server --dir DIR [--port P] [--timeout S] [--first K]
// It prints the base URL to give `ails evolve --llm-url`, and serves until killed.

#include "app/ErrorReporting.h"
#include "app/Version.h"
#include "tests/evolve/FileAnswerer.h"
#include "tests/evolve/LoopbackServer.h"

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <thread>

int main(int argc, char** argv) {
  CLI::App app("An OpenAI-compatible endpoint on loopback whose answers are read from files");
  std::string dir;
  int port = 0, first = 1;
  double timeout = 3600;
  app.add_option("--dir", dir, "Folder for request-K.{json,md} and answer-K.md")->required();
  app.add_option("--port", port, "Port on 127.0.0.1 (0: any free one)")->check(CLI::Range(0, 65535));
  app.add_option("--timeout", timeout, "Seconds to wait for an answer file before a 504")->check(CLI::PositiveNumber);
  app.add_option("--first", first, "Number of the first request (to go on in a used folder)")
      ->check(CLI::Range(1, 1 << 30));
  app.set_version_flag("--version", ails::app::versionText("file_llm_server"));
  if (const auto end = ails::app::parseCommandLine(app, argc, argv)) return *end;
  try {
    ails::test::FileAnswerer answerer(dir, timeout, first);
    ails::test::LoopbackServer server(port);
    server.setResponder([&answerer](const std::string& body) { return answerer.answer(body); });
    std::printf("%s\n", server.baseUrl().c_str());
    std::fflush(stdout);
    for (;;) std::this_thread::sleep_for(std::chrono::hours(1));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return ails::app::kExitBadInput;
  }
}
