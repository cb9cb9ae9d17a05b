#pragma once
// Answers chat-completion requests from files, so that a person or another
// program can play the model behind `ails evolve`: request k is written to
// DIR/request-k.json (the body as sent) and DIR/request-k.md (its messages as
// text), and the answer is the assistant text in DIR/answer-k.md once that
// file appears (write it elsewhere and rename it into place). Token counts are
// estimates, a token per 4 bytes, since no tokenizer is involved.

#include "tests/evolve/LoopbackServer.h"

#include <atomic>
#include <string>

namespace ails::test {

class FileAnswerer {
 public:
  // Numbers requests from `firstRequest` (to go on in a folder a stopped server left).
  FileAnswerer(std::string dir, double timeoutSeconds, int firstRequest = 1);
  // The responder for LoopbackServer::setResponder; thread-safe.
  CannedResponse answer(const std::string& body);

 private:
  std::string dir_;
  double timeoutSeconds_;
  std::atomic<int> next_;
};

// The messages of a chat-completions body as markdown, a heading per message.
std::string renderMessages(const std::string& body);

}  // namespace ails::test
