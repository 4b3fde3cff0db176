// The run summary's measures on synthetic runs whose answers are known exactly: g(y) integrates to
// the dissipated energy over the thickness, the area is the path integral of load over opening cut
// at the chosen opening, the crack position is the energy-weighted x at the bottom, the inside and
// outside energies add up to the bottom's, the peak profile is the peak step's state; the summary
// file gives back what was written; the statistics are the sample mean and sd; the groups' split
// of the items is a partition, largest first.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "mesofrac/study/run_summary.hpp"
#include "mesofrac/study/study_plan.hpp"
#include "mesofrac/study/study_statistics.hpp"
#include "mesofrac/study/summary_file.hpp"

namespace {

using namespace mesofrac;

struct SyntheticRun {
  core::MesoStructure band;
  coupling::FractureRunSettings settings;
  coupling::FractureRunResult result;
};

// A band of `contacts` facets at random centroids of |x| <= 25 mm, 0 <= y <= D, and a history
// P = k w up to w = 0.2 mm and back down; a state at every step with random energies growing.
SyntheticRun syntheticRun(std::size_t contacts, unsigned seed) {
  SyntheticRun r;
  r.settings.specimen = core::hooverBeam("Da");
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> x(-0.025, 0.025), y(0, r.settings.specimen.depth), e(0, 1e-4);
  for (std::size_t k = 0; k < contacts; ++k) {
    core::Facet f;
    f.centroid = {x(rng), y(rng), 0.02};
    r.band.facets.push_back(f);
  }
  const double k = 5e6;  // N/m
  for (int step = 0; step <= 30; ++step) {
    coupling::HistoryRow h;
    h.step = step;
    h.cmod = step <= 20 ? step * 1e-5 : 2e-4 + (step - 20) * 2e-5;  // 0.2 mm at step 20
    h.load = step <= 20 ? k * h.cmod : k * 2e-4 * (1 - 0.05 * (step - 20));
    h.dissipatedEnergy = 1e-3 * step;
    r.result.history.push_back(h);
    coupling::SavedState s;
    s.step = step;
    for (std::size_t c = 0; c < contacts; ++c) s.dissipated.push_back(e(rng) * step);
    r.result.states.push_back(s);
  }
  r.result.status = coupling::RunStatus::Completed;
  return r;
}

double total(const std::vector<double>& v) {
  double t = 0;
  for (double x : v) t += x;
  return t;
}

// The energy of the contacts at or above the notch tip.
double aboveTheNotch(const SyntheticRun& r, const std::vector<double>& e) {
  double t = 0;
  for (std::size_t k = 0; k < e.size(); ++k)
    if (r.band.facets[k].centroid[1] >= r.settings.specimen.notchDepth) t += e[k];
  return t;
}

TEST(RunSummary, ProfileIntegratesToTheDissipatedEnergyAboveTheNotchTipOverTheThickness) {
  SyntheticRun r = syntheticRun(2000, 1);
  r.settings.specimen.notchDepth = 0.012;
  study::SummaryOptions o;
  o.profileBinHeight = 0.0035;  // not a divisor of D - a0: the last strip is partly outside
  const study::RunSummary s = study::summarize(r.result, r.band, r.settings, o);
  ASSERT_EQ(s.profileHeights.size(), static_cast<std::size_t>(std::ceil(0.028 / 0.0035)));
  EXPECT_DOUBLE_EQ(s.profileHeights.front(), 0.5 * 0.0035);  // from the notch tip
  const double b = r.settings.specimen.thickness;
  const double end = aboveTheNotch(r, r.result.states.back().dissipated), peak = aboveTheNotch(r, r.result.states[20].dissipated);
  EXPECT_LT(end, total(r.result.states.back().dissipated));  // some contacts lie beside the notch
  EXPECT_NEAR(total(s.profileAtEnd) * o.profileBinHeight * b, end, 1e-12 * end);
  EXPECT_NEAR(total(s.profileAtPeak) * o.profileBinHeight * b, peak, 1e-12 * peak);
  EXPECT_EQ(s.peakStep, 20);
  EXPECT_EQ(s.peakStateStep, 20);
}

TEST(RunSummary, AreaIsThePathIntegralOfLoadOverOpeningCutAtTheOpening) {
  const SyntheticRun r = syntheticRun(10, 2);
  study::SummaryOptions o;
  o.areaOpening = 0.15e-3;  // on the rising line P = k w: k w^2 / 2
  study::RunSummary s = study::summarize(r.result, r.band, r.settings, o);
  EXPECT_NEAR(s.area, 0.5 * 5e6 * 0.15e-3 * 0.15e-3, 1e-15);
  EXPECT_DOUBLE_EQ(s.areaEnd, 0.15e-3);
  EXPECT_DOUBLE_EQ(s.peakLoad, 5e6 * 2e-4);
  EXPECT_DOUBLE_EQ(s.peakOpening, 2e-4);
  EXPECT_DOUBLE_EQ(s.nominalStrength, 3 * s.peakLoad * r.settings.specimen.span /
                                          (2 * r.settings.specimen.thickness * std::pow(r.settings.specimen.depth, 2)));
  // Beyond the end of the run: the whole path, and the opening it reached.
  o.areaOpening = 1.0;
  s = study::summarize(r.result, r.band, r.settings, o);
  double expected = 0.5 * 5e6 * 2e-4 * 2e-4;  // the rising part
  for (int i = 21; i <= 30; ++i)
    expected += 0.5 * (r.result.history[i - 1].load + r.result.history[i].load) * 2e-5;
  EXPECT_NEAR(s.area, expected, 1e-12 * expected);
  EXPECT_DOUBLE_EQ(s.areaEnd, r.result.history.back().cmod);
  // A snap-back (the opening closing) counts against the area: the path integral.
  SyntheticRun back = r;
  back.result.history[25].cmod = back.result.history[23].cmod;
  const study::RunSummary b = study::summarize(back.result, back.band, back.settings, o);
  EXPECT_LT(b.area, s.area);
}

TEST(RunSummary, CrackPositionAndTheEnergiesInsideAndOutsideTheCrackBand) {
  SyntheticRun r = syntheticRun(3000, 3);
  r.settings.specimen.notchDepth = 0.012;
  study::SummaryOptions o;
  const study::RunSummary s = study::summarize(r.result, r.band, r.settings, o);
  const auto& e = r.result.states.back().dissipated;
  double energy = 0, moment = 0, bottom = 0;
  for (std::size_t k = 0; k < e.size(); ++k) {
    const auto& c = r.band.facets[k].centroid;
    if (c[1] < 0.012 + 0.004) {
      energy += e[k];
      moment += e[k] * c[0];
    }
    if (c[1] < o.bottomHeight) bottom += e[k];
  }
  EXPECT_NEAR(s.crackPosition, moment / energy, 1e-15);
  EXPECT_NEAR(s.energyInside + s.energyOutside, bottom, 1e-12 * bottom);
  EXPECT_GT(s.energyInside, 0);
  EXPECT_GT(s.energyOutside, 0);  // contacts reach |x| = 25 mm, beyond the 15 mm half width
  EXPECT_EQ(s.crackOutsideNotch, std::fabs(s.crackPosition) > r.settings.mesoStructure.dMax);
}

TEST(RunSummary, UnderGaugeControlTheOpeningIsTheLargestGauge) {
  coupling::HistoryRow h;
  h.cmod = 1e-5;
  EXPECT_DOUBLE_EQ(study::openingOf(h), 1e-5);
  h.gauges = {1e-6, 4e-6, 2e-6};
  EXPECT_DOUBLE_EQ(study::openingOf(h), 4e-6);
}

TEST(RunSummary, TheSummaryFileGivesBackWhatWasWritten) {
  const SyntheticRun r = syntheticRun(500, 4);
  study::RunSummary s = study::summarize(r.result, r.band, r.settings, study::SummaryOptions{});
  s.item = "Da_f1_r3";
  s.geometry = "Da";
  s.seed = 4;
  s.library = 1;
  s.realization = 3;
  s.reason = "the load fell below 30 % of its maximum";
  const std::string file = (std::filesystem::temp_directory_path() / "mesofrac_test_summary.h5").string();
  study::writeSummary(file, s);
  const study::RunSummary t = study::readSummary(file);
  std::filesystem::remove(file);
  EXPECT_EQ(t.item, s.item);
  EXPECT_EQ(t.geometry, s.geometry);
  EXPECT_EQ(t.reason, s.reason);
  EXPECT_EQ(t.status, "completed");
  EXPECT_EQ(t.library, 1);
  EXPECT_EQ(t.realization, 3);
  EXPECT_EQ(t.peakStep, s.peakStep);
  EXPECT_EQ(t.peakLoad, s.peakLoad);
  EXPECT_EQ(t.area, s.area);
  EXPECT_EQ(t.crackPosition, s.crackPosition);
  EXPECT_EQ(t.profileAtEnd, s.profileAtEnd);
  EXPECT_EQ(t.profileAtPeak, s.profileAtPeak);
  EXPECT_EQ(t.curveNominalStress, s.curveNominalStress);
}

TEST(StudyStatistics, MeanAndSampleStandardDeviationPerGeometryAndKind) {
  std::vector<study::RunSummary> runs(5);
  const double loads[] = {1000, 1100, 1300, 2000, 7};
  for (int i = 0; i < 5; ++i) {
    runs[i].geometry = i < 3 ? "Da" : "Ca";
    runs[i].library = i == 3 ? 0 : -1;
    runs[i].peakLoad = loads[i];
    runs[i].endLoad = 0.3 * loads[i];
    runs[i].status = i == 4 ? "failed" : "completed";
  }
  runs[2].status = "stopped";  // past its peak (30 % of it): used
  runs.push_back(runs[0]);
  runs.back().status = "stopped";
  runs.back().endLoad = 0.95 * runs.back().peakLoad;  // stopped near its peak: not used
  const auto groups = study::studyStatistics(runs, {"lc40"});
  ASSERT_EQ(groups.size(), 3u);
  EXPECT_EQ(groups[0].geometry, "Da");
  EXPECT_EQ(groups[0].kind, "deterministic");
  EXPECT_EQ(groups[0].completed, 2);
  EXPECT_EQ(groups[0].stopped, 2);
  EXPECT_EQ(groups[0].used, 3);
  EXPECT_NEAR(groups[0].peakLoad.mean, 3400.0 / 3, 1e-12);
  EXPECT_NEAR(groups[0].peakLoad.sd, std::sqrt((std::pow(1000 - 3400.0 / 3, 2) + std::pow(1100 - 3400.0 / 3, 2) +
                                                std::pow(1300 - 3400.0 / 3, 2)) / 2), 1e-9);
  EXPECT_EQ(groups[1].kind, "lc40");
  EXPECT_EQ(groups[1].peakLoad.sd, 0.0);  // a single run
  EXPECT_EQ(groups[2].failed, 1);
  EXPECT_EQ(groups[2].used, 0);  // a failed run enters no statistic
  EXPECT_EQ(groups[2].peakLoad.mean, 0.0);
}

TEST(StudyPlan, TheGroupsTakeTheItemsLargestFirst) {
  study::StudyPlan plan;
  const double costs[] = {1, 8, 2, 8, 3, 1, 5};
  for (std::size_t i = 0; i < 7; ++i) {
    study::StudyItem item;
    item.index = i;
    item.cost = costs[i];
    plan.items.push_back(item);
  }
  // Largest first; equal costs in plan order (1 before 3, 0 before 5).
  const std::vector<std::size_t> expected = {1, 3, 6, 4, 2, 0, 5};
  EXPECT_EQ(study::itemsByCost(plan), expected);
}

}  // namespace
