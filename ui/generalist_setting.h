#pragma once
// The generalist file the desktop's learned planners (generalist, generalist-lookahead) fly, as
// `--generalist FILE` is the CLI's: the shipped file unless the user chose another (Tools >
// Generalist file...), kept in the user's settings. A flight, a comparison or a benchmark reads it
// once when it starts, and flies that file to its end.
#include <QString>

#include <string>
#include <vector>

namespace seeker::ui {

// The chosen file, or empty for the shipped one.
QString generalistFileSetting();
// What a run of these planners records as its generalist file: the chosen one when one of them is
// a learned planner, else empty (none flies it).
std::string generalistFileFor(const std::vector<std::string>& planners);
// Keeps path as the file the learned planners fly, once it reads as a generalist file (its policy
// or a checkpoint of its training); false, with the reason in the user's words, otherwise.
bool chooseGeneralistFile(const QString& path, QString& why);
// Back to the shipped file.
void useShippedGeneralist();
// "the shipped generalist" or the chosen file's name, for labels and tooltips.
QString generalistLabel();

}  // namespace seeker::ui
