#include "render/benchmark/GnuplotChart.h"

#include <cstring>
#include <fstream>
#include <sstream>

#include <spawn.h>
#include <sys/wait.h>

extern char** environ;

namespace penumbra {

namespace {

// gnuplot strings in double quotes: backslash and quote escaped.
std::string quoted(const std::string& text) {
    std::string out = "\"";
    for (char c : text) {
        if (c == '"' || c == '\\')
            out += '\\';
        out += c;
    }
    return out + "\"";
}

// Labels travel in the data file as one column: no blanks, no quotes.
std::string dataLabel(const std::string& label) {
    std::string out = label.empty() ? "-" : label;
    for (char& c : out) {
        if (c == ' ' || c == '\t' || c == '"')
            c = '_';
    }
    return out;
}

} // namespace

std::string gnuplotData(const Chart& chart) {
    std::ostringstream out;
    out.precision(9);
    for (size_t s = 0; s < chart.series.size(); ++s) {
        if (s)
            out << "\n\n";
        out << "# " << chart.series[s].title << "\n";
        for (const ChartPoint& p : chart.series[s].points)
            out << p.x << " " << p.y << " " << dataLabel(p.label) << "\n";
    }
    return out.str();
}

std::string gnuplotScript(const Chart& chart, const std::filesystem::path& dataFile,
                          const std::filesystem::path& png, int width, int height) {
    std::ostringstream gp;
    gp << "set terminal pngcairo size " << width << "," << height
       << " enhanced font \"DejaVu Sans,10\"\n";
    gp << "set output " << quoted(png.string()) << "\n";
    gp << "set title " << quoted(chart.title) << " noenhanced\n";
    gp << "set xlabel " << quoted(chart.xLabel) << " noenhanced\n";
    gp << "set ylabel " << quoted(chart.yLabel) << " noenhanced\n";
    gp << "set grid\nset key outside right top noenhanced\n";
    if (chart.logX)
        gp << "set logscale x\n";
    if (chart.logY)
        gp << "set logscale y\n";
    gp << "plot ";
    for (size_t s = 0; s < chart.series.size(); ++s) {
        const ChartSeries& series = chart.series[s];
        if (s)
            gp << ", \\\n     ";
        gp << quoted(dataFile.string()) << " index " << s << " using 1:2 with "
           << (series.connect ? "linespoints" : "points") << " pointsize 1.2 title "
           << quoted(series.title);
        if (series.showLabels)
            gp << ", \\\n     " << quoted(dataFile.string()) << " index " << s
               << " using 1:2:3 with labels noenhanced font \",8\" offset 0.8,0.6 left notitle";
    }
    gp << "\n";
    return gp.str();
}

std::string plotPng(const Chart& chart, const std::filesystem::path& png, int width, int height) {
    std::filesystem::path dataFile = png, scriptFile = png;
    dataFile.replace_extension(".dat");
    scriptFile.replace_extension(".gp");
    {
        std::ofstream data(dataFile);
        data << gnuplotData(chart);
        std::ofstream script(scriptFile);
        script << gnuplotScript(chart, dataFile, png, width, height);
        if (!data || !script)
            return "cannot write " + scriptFile.string();
    }
    // Spawned without a shell, so no file name is ever interpreted as shell syntax.
    std::string program = "gnuplot", script = scriptFile.string();
    char* argv[] = {program.data(), script.data(), nullptr};
    pid_t pid = 0;
    if (const int error = posix_spawnp(&pid, "gnuplot", nullptr, nullptr, argv, environ)) {
        return "cannot run gnuplot (" + std::string(std::strerror(error)) +
               "; apt-get install gnuplot-nox); the data and script are in " + script;
    }
    int status = 0;
    if (waitpid(pid, &status, 0) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
        return "gnuplot failed on " + script + " (exit status " +
               std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")";
    return {};
}

} // namespace penumbra
