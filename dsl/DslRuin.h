#pragma once
// A .rh heuristic as a solver ruin heuristic: fills the runtime context from
// the solution view, runs the interpreter or the JIT code, which write the
// selection straight into the caller's buffer, and keeps an account of faults
// (status, source location, fuel).

#include "dsl/Executable.h"
#include "dsl/Frontend.h"
#include "solver/RuinHeuristic.h"

#include <memory>
#include <string>
#include <vector>

namespace ails::dsl {

// Fuel per call by default (dsl/FuelCost.h): ample for the paper's heuristics
// on the AGS instances (DDD sweeps all customers per radius step: 174 M on
// Flanders2 at omega 100), small enough that the worst program within the
// limits takes about a second per call (bench/FuelBenchmark.cpp: at most
// 3.2 ns per unit in the interpreter and 1.8 in the JIT on a quiet core, 5.9
// in the interpreter with the other core busy).
constexpr std::int64_t kDefaultFuel = 200'000'000;

struct RunOutcome {
  RuntimeStatus status = RuntimeStatus::Ok;
  int site = -1;
  std::int64_t fuelUsed = 0;
};

class DslRuin : public solver::RuinHeuristic {
 public:
  // `params` holds one value per declared parameter, in declaration order.
  DslRuin(std::shared_ptr<const CheckedProgram> program, std::unique_ptr<Executable> code,
          std::vector<ParamValue> params, std::int64_t fuel, std::string label);

  std::string name() const override { return label_; }
  int select(const solver::SolutionView& view, int omega, solver::Random& random,
             solver::SelectionBuffer& selected) override;
  std::string lastFault() const override;

  RunOutcome lastOutcome() const;
  // For tests: the selection stamp, as if that many calls had been made.
  void setStampForTesting(std::uint32_t stamp) { ctx_.stamp = stamp; }
  // "file.rh:3:9: R1 loop budget exhausted ..." for an outcome.
  std::string describe(const RunOutcome& outcome) const;

 private:
  // The stamp after which the stamps restart from 0.
  static constexpr std::uint32_t kLastStamp = 0xffffffff;

  int runNative(const solver::SolutionView& view, int omega, solver::Random& random, solver::SelectionBuffer& selected);
  [[gnu::noinline]] int prepareAndSelect(const solver::SolutionView& view, int omega, solver::Random& random,
                                         solver::SelectionBuffer& selected);
  [[gnu::noinline]] void bind(const solver::SolutionView& view);
  [[gnu::noinline]] void allocateArrays(std::int64_t stride);
  [[gnu::noinline]] void restartStamps();
  [[gnu::noinline]] void keepFault();
  [[gnu::noinline]] std::int32_t interpret(const solver::SolutionView& view, int omega, solver::Random& random,
                                           solver::SelectionBuffer& selected);

  std::shared_ptr<const CheckedProgram> program_;
  std::unique_ptr<Executable> code_;
  std::vector<ParamValue> params_;
  std::int64_t fuel_;
  std::string label_;
  NativeEntry native_;  // JIT code is called without the virtual hop
  const solver::Instance* boundInstance_ = nullptr;
  const solver::NeighbourLists* boundNeighbours_ = nullptr;
  RhContext ctx_{};
  RhHost host_{};
  std::int32_t status_ = 0;  // of the last call
  RunOutcome lastFault_;
  std::vector<std::uint32_t> stamps_;  // the stamp is ctx_.stamp
  std::vector<RhOffer> pool_;
  std::vector<std::uint64_t> arrayStorage_;
  std::vector<double> centroids_;
};

}  // namespace ails::dsl
