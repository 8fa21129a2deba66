#include "render/sequence/JUnitReport.h"

#include <cstdio>
#include <fstream>
#include <sstream>

namespace penumbra {

namespace {

std::string escaped(const std::string& text) {
    std::string out;
    for (const char c : text) {
        switch (c) {
        case '&':
            out += "&amp;";
            break;
        case '<':
            out += "&lt;";
            break;
        case '>':
            out += "&gt;";
            break;
        case '"':
            out += "&quot;";
            break;
        case '\'':
            out += "&apos;";
            break;
        default:
            // XML 1.0 forbids most control characters even when escaped.
            if (static_cast<unsigned char>(c) >= 0x20 || c == '\n' || c == '\t')
                out += c;
        }
    }
    return out;
}

std::string seconds(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3f", value);
    return text;
}

} // namespace

std::string junitXml(const std::string& suiteName, const std::vector<SceneTestResult>& results) {
    size_t failures = 0, errors = 0;
    double total = 0.0;
    for (const SceneTestResult& r : results) {
        failures += r.outcome == SceneTestResult::Outcome::Failed;
        errors += r.outcome == SceneTestResult::Outcome::Error;
        total += r.seconds;
    }
    std::ostringstream xml;
    const std::string counts = "tests=\"" + std::to_string(results.size()) + "\" failures=\"" +
                               std::to_string(failures) + "\" errors=\"" + std::to_string(errors) +
                               "\" time=\"" + seconds(total) + "\"";
    xml << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    xml << "<testsuites name=\"" << escaped(suiteName) << "\" " << counts << ">\n";
    xml << "  <testsuite name=\"" << escaped(suiteName) << "\" " << counts << ">\n";
    for (const SceneTestResult& r : results) {
        xml << "    <testcase classname=\"" << escaped(suiteName + "." + r.caseName) << "\" name=\""
            << escaped(r.frameName) << "\" time=\"" << seconds(r.seconds) << "\"";
        if (r.outcome == SceneTestResult::Outcome::Passed) {
            xml << ">\n";
            if (!r.details.empty())
                xml << "      <system-out>" << escaped(r.details) << "</system-out>\n";
        } else {
            const char* tag = r.outcome == SceneTestResult::Outcome::Failed ? "failure" : "error";
            xml << ">\n      <" << tag << " message=\"" << escaped(r.message) << "\">"
                << escaped(r.details) << "</" << tag << ">\n";
        }
        xml << "    </testcase>\n";
    }
    xml << "  </testsuite>\n</testsuites>\n";
    return xml.str();
}

std::string writeJUnitReport(const std::filesystem::path& file, const std::string& suiteName,
                             const std::vector<SceneTestResult>& results) {
    if (file.has_parent_path())
        std::filesystem::create_directories(file.parent_path());
    std::ofstream out(file, std::ios::binary);
    if (out << junitXml(suiteName, results); !out)
        return file.string() + ": cannot write the JUnit report";
    return {};
}

} // namespace penumbra
