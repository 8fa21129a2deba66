#pragma once
// Charts for the benchmark's reports, drawn by gnuplot (Debian's gnuplot-nox, pngcairo terminal):
// we write the data and a script next to the PNG and run gnuplot on them, so every plot can be
// re-drawn or restyled from the files it leaves.

#include <filesystem>
#include <string>
#include <vector>

namespace penumbra {

struct ChartPoint {
    double x = 0.0, y = 0.0;
    std::string label; // drawn next to the point when the series shows labels
};

struct ChartSeries {
    std::string title;
    std::vector<ChartPoint> points;
    bool connect = false;    // line through the points in their order (a front, a scaling curve)
    bool showLabels = false; // each point's label beside it
};

struct Chart {
    std::string title, xLabel, yLabel;
    bool logX = false, logY = false;
    std::vector<ChartSeries> series;
};

// The gnuplot script that draws `chart` into `png`, reading `dataFile` (one block per series).
std::string gnuplotScript(const Chart& chart, const std::filesystem::path& dataFile,
                          const std::filesystem::path& png, int width, int height);
// The data file: one block per series ("x y label" rows), blocks separated by two blank lines.
std::string gnuplotData(const Chart& chart);

// Writes <png stem>.dat and <png stem>.gp beside `png` and runs gnuplot. Returns "" or what
// failed (gnuplot missing, its exit status).
[[nodiscard]] std::string plotPng(const Chart& chart, const std::filesystem::path& png,
                                  int width = 960, int height = 600);

} // namespace penumbra
