// What a training run leaves about its learner: learner.csv (losses, temperature, entropy and the
// gate's values, learner_log's rows) and their plots.
#pragma once

#include <string>
#include <vector>

#include "components/learner.h"

namespace ohprl::sessions {

/// learner.csv, and plots/learner_losses.png and plots/beta.png when there are rows.
void write_learner_outputs(const std::string& directory, const std::vector<LearnerRow>& rows);

}  // namespace ohprl::sessions
