#pragma once
// The equilibrium search (hull.mode: equilibrium): the running attitude of a towed hull found
// from captive runs, as a captive model test finds it, instead of waiting for a free hull to settle
// through its heave and pitch periods. Two unknowns, the CoG's rise above its static float and the
// trim; two residuals, lift - weight and the moment about the towing point (fluid plus weight,
// bow up positive; zero where the rig's hinge would carry none). The first run holds the hull at
// Savitsky's running attitude (the static float where his method does not apply), the next two
// move heave and trim by a probe each, which gives a finite-difference Jacobian; from then on
// Newton steps from the best point so far with Broyden's update of the Jacobian (the "good"
// form), each step shortened to a trust radius (at first a dp of heave and 2 deg of trim; a new
// best point doubles it, a step that made things worse halves it to half that step's length and
// is followed by a fresh Newton step from the best point). Each run is an ordinary captive run of
// its own folder (ID-eqK), so a stopped search continues where it stopped: the history is read
// back from the run folders, up to the first one held at another attitude. The
// first run starts from rest and lasts time.end; the later ones continue the previous run's flow
// (its final checkpoint, the hull moved to the new attitude: run/continued_flow.hpp) for
// time.continued_length, so the current, the wake and the tank's waves need not be made again.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "froude/towtank/tank_case.hpp"
#include "froude/towtank/tow_analysis.hpp"

namespace froude {

// Converged when |lift - weight| <= 1 % of the weight and |moment| <= 0.5 % of weight x L_OA.
constexpr double kEquilibriumLift = 0.01, kEquilibriumMoment = 0.005;
// The probes of the first Jacobian, as large as the steps that follow: one dp of heave (up when
// the lift exceeds the weight), one degree of trim. (A quarter dp found the Fridsma's lift under
// mDBC flat: 1.5 N less for 7 mm, against 29 N less for the next 14 mm.)
constexpr double kProbeHeaveDp = 1.0, kProbeTrimDeg = 1.0;
// A Newton step moves the hull by at most one dp of heave and this much trim (the whole step
// shortened, its direction kept), and by less after a step that made things worse.
constexpr double kMaxStepTrimDeg = 2.0;

struct EquilibriumPoint {
  double heave = 0, trim = 0;             // the held attitude (m, rad)
  double lift_residual = 0;               // N: lift - weight
  double moment_residual = 0;             // N m: about the towing point, fluid plus weight
  bool converged = false;
};

// One captive run's point of the search, from its analysis.
EquilibriumPoint equilibrium_point(const TowConfig& c, const TowHullModel& hull, const TankLayout& tank,
                                   const ResistanceResult& r);

// The attitude of the search's k-th run (k = history.size()) from the points so far.
std::array<double, 2> next_attitude(const TowConfig& c, const TowHullModel& hull, const TankLayout& tank,
                                    const TowRun& base, const std::vector<EquilibriumPoint>& history);

// The k-th captive run of the search from a speed x dp run of the sweep; with hull.continue_flow
// the runs after the first continue the previous one's flow.
TowRun equilibrium_run(const TowConfig& c, const TowRun& base, int k, const std::array<double, 2>& attitude);

// The search so far from the run folders under runs_dir (finished runs, in order); stops at the
// first missing or unfinished one. `status` gets that run's status ("" when none is missing).
std::vector<ResistanceResult> equilibrium_history(const TowConfig& c, const TowHullModel& hull, const TankLayout& tank,
                                                  const TowRun& base, const std::string& runs_dir,
                                                  const HydrostaticResult* still, std::string* status = nullptr);

// The run that stands for the search in results.csv and the report: the converged one, else the
// one with the smallest residuals in units of their tolerances (a search that ran out of runs,
// its last run noise-limited, is nearer equilibrium at its best point than at its last: the
// Fridsma at dp 0.04 m reached 0.004 N and 0.49 N m at run 7, its last four runs scattered to
// 2.4 N m about the same attitude). The search's own steps start from the same point.
std::size_t equilibrium_row(const TowConfig& c, const TowHullModel& hull, const std::vector<EquilibriumPoint>& history);

// Whether the search is over: converged, or max_iterations runs made.
bool equilibrium_done(const TowConfig& c, const std::vector<EquilibriumPoint>& history);

} // namespace froude
