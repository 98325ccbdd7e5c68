// Tidy CSV export of a store, for analysis outside ltt (R, pandas, a spreadsheet).
#pragma once

#include <string>

#include "ltt/store/result_store.h"

namespace ltt {

// Writes, creating dir if needed (and replacing files of these names):
//   dir/curves.csv    arm,trial,seed,point,episodes,mean_score,sd_score,advice_used
//   dir/episodes.csv  arm,trial,episode,score,length,advice
//   dir/trials.csv    arm,trial,seed,failed,error,seconds, then one column per summary key
//                     present in any trial, sorted by key, empty where a trial lacks it
// Rows follow Load() order; point and the curve are 0-based positions. Doubles are written
// in the shortest form that reads back to the same value (NaN, Inf, -Inf as such); failed and
// JSON booleans as true/false; JSON strings as text; nested JSON as compact JSON text.
// Fields with a comma, quote or line break are quoted, quotes doubled. Throws ltt::Error
// naming the file that could not be written.
void ExportCsv(const ResultStore& store, const std::string& dir);

}  // namespace ltt
