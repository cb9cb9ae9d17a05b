#include "app/ProgressLine.h"

#include "app/BestKnown.h"
#include "solver/InputError.h"
#include "solver/SolutionIo.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

namespace ails::app {

ProgressLine::ProgressLine(bool show, std::optional<double> bestKnown)
    : show_(show), terminal_(isatty(STDERR_FILENO)), bestKnown_(bestKnown) {}

void ProgressLine::onImprovement(const solver::SearchProgress& p) {
  trace_.push_back({p.seconds, p.iteration, p.bestCost});
}

void ProgressLine::onTick(const solver::SearchProgress& p) {
  if (!show_) return;
  if (!terminal_ && p.seconds - lastPrinted_ < 10) return;
  lastPrinted_ = p.seconds;
  draw(p);
}

void ProgressLine::draw(const solver::SearchProgress& p) {
  char gap[32] = "";
  if (bestKnown_) std::snprintf(gap, sizeof gap, "  gap %.3f%%", gapPercent(p.bestCost, *bestKnown_));
  std::string omegas;
  for (double o : p.omegas) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "%s%.1f", omegas.empty() ? "" : "/", o);
    omegas += buf;
  }
  std::fprintf(stderr, "%s%8.1fs  it %10lld  %7.0f it/s  best %s%s  omega %s  eta %.3f%s", terminal_ ? "\r" : "",
               p.seconds, p.iteration, p.seconds > 0 ? p.iteration / p.seconds : 0.0,
               solver::formatCost(p.bestCost).c_str(), gap, omegas.c_str(), p.eta, terminal_ ? "\x1b[K" : "\n");
  std::fflush(stderr);
  drawn_ = true;
}

void ProgressLine::finish() {
  if (show_ && terminal_ && drawn_) std::fputc('\n', stderr);
}

void writeTraceCsv(const std::string& path, const std::vector<TracePoint>& trace) {
  std::ofstream out(path);
  if (!out) throw solver::inputErrorIn(path, "cannot open for writing");
  out << "seconds,iteration,best_cost\n";
  for (const auto& t : trace) out << t.seconds << ',' << t.iteration << ',' << solver::formatCost(t.bestCost) << '\n';
}

std::string formatClock(double seconds) {
  char buf[32];
  const long s = std::lround(std::max(0.0, seconds));
  std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  return buf;
}

}  // namespace ails::app
