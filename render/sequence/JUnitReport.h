#pragma once
// JUnit XML, the report format CI systems (GitLab, Jenkins, GitHub test reporters) read: one
// <testsuite> with a <testcase> per rendered frame of a scene test.
//
//     std::vector<SceneTestResult> results = ...;
//     std::string error = writeJUnitReport("report.xml", "demo", results);

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace penumbra {

struct SceneTestResult {
    std::string caseName;  // the suite case
    std::string frameName; // "t=1.5"
    enum class Outcome { Passed, Failed, Error } outcome = Outcome::Passed;
    std::string message; // why it failed (tolerances exceeded) or could not run
    std::string details; // the metrics
    double seconds = 0.0;
};

std::string junitXml(const std::string& suiteName, const std::vector<SceneTestResult>& results);
// "" or the error naming the file.
[[nodiscard]] std::string writeJUnitReport(const std::filesystem::path& file,
                                           const std::string& suiteName,
                                           const std::vector<SceneTestResult>& results);

// Reads a report that junitXml wrote back into its suite name and results (a farm's tasks each
// write one; mergeJUnitReports joins them). Other producers' JUnit files are not its aim.
// nullopt and `error` naming the file when it is missing or not such a report.
struct JUnitReport {
    std::string suiteName;
    std::vector<SceneTestResult> results;
};
[[nodiscard]] std::optional<JUnitReport> readJUnitReport(const std::filesystem::path& file,
                                                         std::string& error);

// The reports' results in the order given, under the first readable report's suite name (else
// `fallbackName`). A report that is missing or unreadable becomes one error result named after
// its file, so the merged report shows which part of the run is absent.
JUnitReport mergeJUnitReports(const std::vector<std::filesystem::path>& files,
                              const std::string& fallbackName);

} // namespace penumbra
