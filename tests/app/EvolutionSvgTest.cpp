#include "PictureChecks.h"
#include "XmlTree.h"
#include "app/EvolveReport.h"
#include "app/SvgPlot.h"
#include "evolve/EvolveConfig.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <map>

namespace ails::app {
namespace {

namespace fs = std::filesystem;
using evolve::CandidateStatus;

std::string scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("ails-picture-test-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path path = dir / name;
  for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(path.string() + suffix);
  return path.string();
}

long long add(evolve::Archive& archive, int generation, int slot, CandidateStatus status, std::vector<double> gaps,
              long long duplicateOf = 0) {
  evolve::CandidateRecord c;
  c.generation = generation, c.slot = slot, c.op = generation ? "O1" : "seed", c.status = status;
  c.source = "ruin() {}", c.identity = std::to_string(generation * 10 + slot), c.duplicateOf = duplicateOf;
  if (status == CandidateStatus::Evaluated) {
    double sum = 0;
    for (double g : gaps) sum += g;
    c.fitness = sum / static_cast<double>(gaps.size());
  }
  c.id = archive.insertCandidate(c);
  for (std::size_t j = 0; j < gaps.size(); ++j) {
    evolve::EvaluationRecord e;
    e.candidate = c.id, e.job = static_cast<int>(j), e.instance = "X-n101-k25", e.seed = j + 1;
    e.result.gap = gaps[j];
    archive.insertEvaluation(e);
  }
  return c.id;
}

// The y of a marker: a circle's centre, or a path's first point.
double markerY(const test::XmlElement& e) {
  if (e.name == "circle") return std::stod(e.attribute("cy"));
  const std::string d = e.attribute("d");
  return std::stod(d.substr(d.find(',') + 1));
}

std::map<std::string, std::vector<const test::XmlElement*>> markersByStatus(const test::XmlElement& svg) {
  std::map<std::string, std::vector<const test::XmlElement*>> out;
  for (const auto* m : test::byClass(svg, "candidate"))
    for (const char* s : {"evaluated", "early_stopped", "duplicate", "faulty", "invalid", "rejected", "pending"})
      if (m->hasClass(s)) out[s].push_back(m);
  return out;
}

TEST(EvolutionSvgTest, EveryCandidateHasAMarkerByItsKind) {
  evolve::EvolveConfig config;
  config.generations = 1;
  evolve::Archive archive = evolve::Archive::create(scratch("kinds.sqlite"), evolve::toJson(config));
  const long long first = add(archive, 0, 0, CandidateStatus::Evaluated, {1.0, 1.0});
  add(archive, 0, 1, CandidateStatus::Evaluated, {1.1, 1.3});
  add(archive, 0, 2, CandidateStatus::Evaluated, {1.4, 1.4});
  add(archive, 1, 0, CandidateStatus::Evaluated, {0.8, 1.0});
  add(archive, 1, 1, CandidateStatus::EarlyStopped, {2.0, 2.4});
  add(archive, 1, 2, CandidateStatus::Duplicate, {1.0, 1.0}, first);
  add(archive, 1, 3, CandidateStatus::Faulty, {});
  add(archive, 1, 4, CandidateStatus::Invalid, {});
  add(archive, 1, 5, CandidateStatus::Rejected, {});
  add(archive, 1, 6, CandidateStatus::Pending, {});
  archive.savePopulation(0, {1, 2, 3});
  archive.savePopulation(1, {4, 1, 2});

  const test::XmlElement svg = test::parseXml(evolutionSvg(archive));
  EXPECT_EQ(test::byClass(svg, "candidate").size(), 10u);
  auto markers = markersByStatus(svg);
  for (const char* s : {"early_stopped", "duplicate", "faulty", "invalid", "rejected", "pending"})
    EXPECT_EQ(markers[s].size(), 1u) << s;
  EXPECT_EQ(markers["evaluated"].size(), 4u);

  auto tip = [](const test::XmlElement* m) { return m->children.at(0).text; };
  EXPECT_EQ(tip(markers["early_stopped"][0]), "#5 generation 1 O1: early_stopped, 2.200 %");
  EXPECT_EQ(tip(markers["duplicate"][0]), "#6 generation 1 O1: duplicate of #1, 1.000 %");
  EXPECT_NEAR(markerY(*markers["duplicate"][0]), markerY(*markers["evaluated"][0]), 4);  // at its original

  // The ones without a value in the band above the value axis.
  const auto frame = test::findAll(svg, [](auto& e) { return e.name == "rect" && e.attribute("stroke") == "#555"; });
  ASSERT_EQ(frame.size(), 1u);
  const double frameTop = std::stod(frame[0]->attribute("y"));
  for (const char* s : {"faulty", "invalid", "rejected", "pending"})
    EXPECT_LT(markerY(*markers[s][0]) + 3.3, frameTop) << s;
  for (const auto* m : markers["evaluated"]) EXPECT_GT(markerY(*m), markerY(*markers["early_stopped"][0]));

  const auto legend = test::textsUnder(svg, "legend");
  for (const char* entry : {"evaluated: mean gap (4)", "stopped early: mean of its first runs (1)",
                            "duplicate: at its original's value (1)", "faulty (1)", "invalid: did not check (1)",
                            "rejected by the pre-screen (1)", "not finished (1)", "best evaluated so far",
                            "worst in the population", "a generation (2)"})
    EXPECT_NE(std::find(legend.begin(), legend.end(), entry), legend.end()) << entry;
  EXPECT_EQ(test::byClass(svg, "generation-boundary").size(), 1u);
  EXPECT_EQ(test::byClass(svg, "best").size(), 1u);
  EXPECT_EQ(test::byClass(svg, "worst").size(), 1u);
  test::expectRoundLinearTicks(test::textsUnder(svg, "y-ticks"));
  for (const auto* m : test::byClass(svg, "candidate")) {
    const std::string colour = m->attribute(m->attribute("fill") == "none" ? "stroke" : "fill");
    EXPECT_TRUE(std::count(okabeIto().begin(), okabeIto().end(), colour) || colour == "#8c8c8c") << colour;
  }
}

TEST(EvolutionSvgTest, AnArchiveWithoutCandidatesIsAnEmptyPlot) {
  const evolve::Archive archive = evolve::Archive::create(scratch("empty.sqlite"), evolve::toJson({}));
  const test::XmlElement svg = test::parseXml(evolutionSvg(archive));
  EXPECT_TRUE(test::byClass(svg, "candidate").empty());
}

TEST(EvolutionSvgTest, TheTrainingRunShowsAllItsCandidates) {
  const evolve::Archive archive = evolve::Archive::openReadOnly(AILS_SOURCE_DIR "/docs/evolve-train10/train.sqlite");
  const auto candidates = archive.candidates();
  const test::XmlElement svg = test::parseXml(evolutionSvg(archive));
  EXPECT_EQ(test::byClass(svg, "candidate").size(), candidates.size());
  auto markers = markersByStatus(svg);
  for (const char* s : {"evaluated", "early_stopped", "duplicate", "faulty"})
    EXPECT_EQ(markers[s].size(), static_cast<std::size_t>(std::count_if(
                                     candidates.begin(), candidates.end(),
                                     [&](const auto& c) { return std::string(evolve::statusName(c.status)) == s; })))
        << s;
  test::expectRoundLinearTicks(test::textsUnder(svg, "x-ticks"));
  test::expectRoundLinearTicks(test::textsUnder(svg, "y-ticks"));
  const auto generations = test::textsUnder(svg, "generations");
  EXPECT_NE(std::find(generations.begin(), generations.end(), "50"), generations.end());
}

}  // namespace
}  // namespace ails::app
