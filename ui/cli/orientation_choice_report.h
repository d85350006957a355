#pragma once
// What `flexnav eval-orientation --batch DIR --loto` prints: each held-out trial's error with the
// constants chosen on the others, the leave-one-trial-out mean, the in-sample means for
// comparison, and the simulated cases.
#include <ostream>

#include "core/orientation/ahrs_selection.h"

namespace flexnav {

void printAhrsChoice(std::ostream& out, const AhrsChoiceCases& cases, const AhrsChoiceReport& report,
                     const std::vector<CandidateConstant>& grid);

}  // namespace flexnav
