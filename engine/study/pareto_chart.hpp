#pragma once
// A gnuplot script for a cost-against-error chart read from a CSV file: log-log axes, one colour a group, the
// Pareto front joined and ringed, every point labelled where its label overlaps no marker, no other label and
// not the key.
#include <string>
#include <vector>

namespace cellsim {

struct ChartPoint {
    std::string group, label;
    double x = 0, y = 0;     // in the units of the CSV columns; points without a positive finite x and y are left out
    bool on_front = false;   // on the Pareto front: ringed, joined, labelled first
    int label_priority = 0;  // among the points off the front, lower numbers are labelled (placed) first
};

struct ChartGroup {
    std::string name, colour;  // colour as "#rrggbb"
    int point_type = 7;        // gnuplot pt
};

struct ParetoChart {
    std::string comment;                 // the script's first line, after "# "
    std::string title;                   // gnuplot double-quoted string text ("\\n" breaks the line)
    std::string x_label, y_label;
    std::string csv_file;                // read by the script, relative to its directory
    std::string group_column, x_column, y_column;
    std::string png_file;                // written by the script, relative to its directory
    std::vector<ChartGroup> groups;      // the groups plotted from the CSV, in key order
    std::vector<ChartPoint> points;      // what the CSV holds: placed labels and the front
};

// The script; run it in the directory that holds csv_file (`gnuplot script.gp`).
std::string paretoGnuplotScript(const ParetoChart& chart);

}  // namespace cellsim
