// The status bar's headline for a set of patterns (GUI text; figures as unfold/unfolding.h).
#pragma once

#include "unfold/unfolding.h"

#include <QString>

namespace sf::gui {

// Whether the pieces sew into the shape (their worst unscaled area error and edge p95 against
// the 1 % / 2 % tolerances, and how many are out of them), then the paper's percent developable.
QString fidelitySummary(const UnfoldResult& u, double percent_developable);

}  // namespace sf::gui
