#include "ui/cli/orientation_choice_report.h"

#include "io/files/text_format.h"

namespace flexnav {

namespace {

std::string gridLine(const std::vector<CandidateConstant>& grid, size_t sets) {
  std::string line = formatted("%zu candidate sets:", sets);
  for (const CandidateConstant& c : grid) {
    line += " " + c.name;
    for (double v : c.values) line += formatted(" %g", v);
    line += ";";
  }
  return line + "\n";
}

void printFolds(std::ostream& out, const AhrsChoiceCases& cases, const AhrsChoiceReport& r,
                const std::vector<CandidateConstant>& grid) {
  out << formatted("%-36s %8s  %s\n", "held-out trial", "total", "chosen on the others");
  for (const LotoFold& f : r.loto.folds)
    out << formatted("%-36s %8.2f  %s\n", cases.trials[f.held_out].name.c_str(), f.score,
                     describeCandidate(grid, r.sets[f.chosen_set]).c_str());
  const ScoreTable totals = totalErrors(r.trials);
  out << formatted("%-36s %8.2f\n", ("LOTO mean over " + std::to_string(totals.front().size()) + " trials").c_str(), r.loto.mean);
  out << formatted("%-36s %8.2f  %s\n", "in-sample, the defaults", meanScore(totals, 0), describeCandidate(grid, r.sets[0]).c_str());
  out << formatted("%-36s %8.2f  %s\n", "in-sample, chosen on all", meanScore(totals, r.chosen_on_all),
                   describeCandidate(grid, r.sets[r.chosen_on_all]).c_str());
  const std::vector<int> kept = timesKeepingBase(grid, foldChoices(r), r.sets[0]);
  out << "folds keeping the default:";
  for (size_t i = 0; i < grid.size(); ++i) out << formatted(" %s %d of %zu;", grid[i].name.c_str(), kept[i], r.loto.folds.size());
  out << "\n";
}

void printCases(std::ostream& out, const char* title, const std::vector<OrientationTrial>& cases, const ErrorTable& errors,
                size_t chosen) {
  if (cases.empty()) return;
  out << formatted("%-68s %8s %8s\n", title, "defaults", "chosen");
  for (size_t c = 0; c < cases.size(); ++c)
    out << formatted("%-68s %8.2f %8.2f\n", cases[c].name.c_str(), errors[0][c].total_deg, errors[chosen][c].total_deg);
  const ScoreTable totals = totalErrors(errors);
  out << formatted("%-68s %8.2f %8.2f\n", "mean", meanScore(totals, 0), meanScore(totals, chosen));
}

}  // namespace

void printAhrsChoice(std::ostream& out, const AhrsChoiceCases& cases, const AhrsChoiceReport& r,
                     const std::vector<CandidateConstant>& grid) {
  out << "leave-one-trial-out choice of the AHRS's free constants (total RMS, deg)\n" << gridLine(grid, r.sets.size());
  if (!cases.for_choosing.empty())
    out << cases.for_choosing.size() << " simulated cases join every fold's choice\n";
  printFolds(out, cases, r, grid);
  printCases(out, "simulated case, for choosing (total RMS, deg)", cases.for_choosing, r.for_choosing, r.chosen_on_all);
  printCases(out, "simulated case, held out (total RMS, deg)", cases.held_out, r.held_out, r.chosen_on_all);
}

}  // namespace flexnav
