#include "render/sequence/JUnitReport.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string_view>
#include <utility>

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

// The inverse of escaped().
std::string unescaped(std::string_view text) {
    static const std::pair<std::string_view, char> kEntities[] = {
        {"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}};
    std::string out;
    for (size_t i = 0; i < text.size();) {
        bool replaced = false;
        for (const auto& [entity, c] : kEntities)
            if (text.substr(i, entity.size()) == entity) {
                out += c;
                i += entity.size();
                replaced = true;
                break;
            }
        if (!replaced)
            out += text[i++];
    }
    return out;
}

// The value of attribute `name` in the start tag `tag` (its text between '<' and '>'); nullopt
// when absent.
std::optional<std::string> attribute(std::string_view tag, std::string_view name) {
    const std::string key = " " + std::string(name) + "=\"";
    const size_t start = tag.find(key);
    if (start == std::string_view::npos)
        return std::nullopt;
    const size_t valueStart = start + key.size();
    const size_t end = tag.find('"', valueStart);
    if (end == std::string_view::npos)
        return std::nullopt;
    return unescaped(tag.substr(valueStart, end - valueStart));
}

// The text between <tag ...> and </tag> inside `body`, and the start tag; nullopt when absent.
std::optional<std::pair<std::string_view, std::string>> element(std::string_view body,
                                                                std::string_view tag) {
    const std::string open = "<" + std::string(tag);
    const std::string close = "</" + std::string(tag) + ">";
    const size_t start = body.find(open);
    if (start == std::string_view::npos)
        return std::nullopt;
    const size_t tagEnd = body.find('>', start);
    const size_t end = body.find(close, tagEnd);
    if (tagEnd == std::string_view::npos || end == std::string_view::npos)
        return std::nullopt;
    return std::pair{body.substr(start, tagEnd - start),
                     unescaped(body.substr(tagEnd + 1, end - tagEnd - 1))};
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

namespace penumbra {

std::optional<JUnitReport> readJUnitReport(const std::filesystem::path& file, std::string& error) {
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        error = file.string() + ": cannot read the JUnit report";
        return std::nullopt;
    }
    const std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string_view text = xml;
    const size_t suiteStart = text.find("<testsuite ");
    const size_t suiteEnd = text.find("</testsuite>");
    const std::optional<std::string> name =
        suiteStart == std::string_view::npos
            ? std::nullopt
            : attribute(text.substr(suiteStart, text.find('>', suiteStart) - suiteStart), "name");
    if (!name || suiteEnd == std::string_view::npos) {
        error = file.string() + ": not a JUnit report of penumbra-render (no complete <testsuite>)";
        return std::nullopt;
    }
    JUnitReport report{*name, {}};
    const std::string classPrefix = *name + ".";
    for (size_t at = text.find("<testcase ", suiteStart); at < suiteEnd;
         at = text.find("<testcase ", at)) {
        const size_t end = text.find("</testcase>", at);
        if (end == std::string_view::npos || end > suiteEnd) {
            error = file.string() + ": testcase " + std::to_string(report.results.size()) +
                    " has no </testcase>";
            return std::nullopt;
        }
        const size_t tagEnd = text.find('>', at);
        const std::string_view tag = text.substr(at, tagEnd - at);
        const std::string_view body = text.substr(tagEnd + 1, end - tagEnd - 1);
        SceneTestResult result;
        const std::optional<std::string> classname = attribute(tag, "classname");
        const std::optional<std::string> frame = attribute(tag, "name");
        if (!classname || !frame) {
            error = file.string() + ": testcase " + std::to_string(report.results.size()) +
                    " lacks its classname or name";
            return std::nullopt;
        }
        result.caseName = classname->starts_with(classPrefix)
                              ? classname->substr(classPrefix.size())
                              : *classname;
        result.frameName = *frame;
        result.seconds = std::atof(attribute(tag, "time").value_or("0").c_str());
        if (auto failure = element(body, "failure")) {
            result.outcome = SceneTestResult::Outcome::Failed;
            result.message = attribute(failure->first, "message").value_or("");
            result.details = failure->second;
        } else if (auto problem = element(body, "error")) {
            result.outcome = SceneTestResult::Outcome::Error;
            result.message = attribute(problem->first, "message").value_or("");
            result.details = problem->second;
        } else if (auto out = element(body, "system-out")) {
            result.details = out->second;
        }
        report.results.push_back(std::move(result));
        at = end;
    }
    return report;
}

JUnitReport mergeJUnitReports(const std::vector<std::filesystem::path>& files,
                              const std::string& fallbackName) {
    JUnitReport merged;
    for (const std::filesystem::path& file : files) {
        std::string error;
        std::optional<JUnitReport> part = readJUnitReport(file, error);
        if (!part) {
            merged.results.push_back({file.stem().string(), "report",
                                      SceneTestResult::Outcome::Error,
                                      error + " (its part of the run did not finish)", "", 0.0});
            continue;
        }
        if (merged.suiteName.empty())
            merged.suiteName = part->suiteName;
        for (SceneTestResult& result : part->results)
            merged.results.push_back(std::move(result));
    }
    if (merged.suiteName.empty())
        merged.suiteName = fallbackName;
    return merged;
}

} // namespace penumbra
