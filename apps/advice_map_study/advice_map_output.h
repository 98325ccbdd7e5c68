// The advice maps as files: a CSV of every cell's count per teacher (what
// scripts/plot_gridworld.py draws), a CSV of the mean learning curves, and a text heat map.
#pragma once

#include <string>
#include <vector>

#include "advice_map_study/advice_map_study.h"

namespace ltt {

// teacher,row,col,kind,count,visits: one line per teacher and cell, kind one of open, wall,
// start, goal, damage (so a plot needs no copy of the layout), count the advice given there
// and visits the student's training decisions there; a teacher spec with a comma or a quote
// is quoted.
std::string AdviceMapCsv(const std::vector<AdviceMapResult>& results);

// teacher,trials,episodes,mean_score,sd_over_trials: the mean greedy score at each point.
std::string AdviceCurvesCsv(const std::vector<AdviceMapResult>& results);

// A 10 x 10 picture of the counts, row 0 at the top: '#' a wall, 'G' the goal, 'X' the
// damaging cell, '.' no advice; the start cell's count is marked with 'S'.
std::string AdviceMapText(const AdviceMapResult& result);
// The same picture of the student's training decisions (result.visits).
std::string VisitMapText(const AdviceMapResult& result);

// The share of a map's advice in cells within Manhattan distance `radius` of `centre`.
double ShareNear(const AdviceCounts& counts, GridCell centre, int radius);

}  // namespace ltt
