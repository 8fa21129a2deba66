#pragma once
// JUnit XML, the report format CI systems (GitLab, Jenkins, GitHub test reporters) read: one
// <testsuite> with a <testcase> per rendered frame of a scene test.
//
//     std::vector<SceneTestResult> results = ...;
//     std::string error = writeJUnitReport("report.xml", "demo", results);

#include <filesystem>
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

} // namespace penumbra
