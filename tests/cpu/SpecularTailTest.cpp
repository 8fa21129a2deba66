// The tail lobe of `--specular-lobes 2` (shaders/common/specular_tail.glsl, fitted by
// scripts/fit-specular-tail.py) against GGX itself, computed here from the formula three.js
// r187's BRDF_GGX evaluates (D_GGX, V_GGX_SmithCorrelated, alpha = max(r, 0.045)^2; Fresnel
// factored out as the mapping's F0 is).

#include "scenegraph/PhongMapping.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

using namespace penumbra;

namespace {

// A `const float NAME[N] = float[N](a, b, ...);` array of the shader include.
std::vector<double> shaderArray(const std::string& text, const std::string& name) {
    const std::regex array("const float " + name + R"(\[\d+\] = float\[\d+\]\(([^)]*)\);)");
    std::smatch match;
    REQUIRE_MESSAGE(std::regex_search(text, match, array), name, " not found");
    std::vector<double> values;
    std::istringstream list(match[1].str());
    for (std::string item; std::getline(list, item, ',');)
        values.push_back(std::stod(item));
    return values;
}

struct TailTable {
    std::vector<double> weight, shininess;

    // The shader's specularTail(): linear between the nodes at roughness 0, 1/(n-1), ..., 1.
    std::pair<double, double> at(double roughness) const {
        const int n = int(weight.size());
        const double x = std::clamp(roughness, 0.0, 1.0) * (n - 1);
        const int i = std::min(int(x), n - 2);
        const double f = x - i;
        return {weight[i] + (weight[i + 1] - weight[i]) * f,
                shininess[i] + (shininess[i + 1] - shininess[i]) * f};
    }
};

TailTable readTable() {
    std::ifstream file(PENUMBRA_SHADER_DIR "/common/specular_tail.glsl");
    REQUIRE_MESSAGE(file.good(), "cannot open " PENUMBRA_SHADER_DIR "/common/specular_tail.glsl");
    std::stringstream text;
    text << file.rdbuf();
    TailTable table{shaderArray(text.str(), "kTailWeight"),
                    shaderArray(text.str(), "kTailShininess")};
    REQUIRE(table.weight.size() == 21);
    REQUIRE(table.shininess.size() == 21);
    return table;
}

// three.js's specular radiance per unit irradiance, D V N.L, times pi: in units of F0 E / pi,
// the classic term's, along the normal view (N.V = 1, N.L = cos 2 theta_h).
double ggx(double roughness, double halfAngle) {
    const double alpha = std::pow(std::max(roughness, 0.045), 2.0);
    const double a2 = alpha * alpha;
    const double nh = std::cos(halfAngle), nl = std::cos(2 * halfAngle), nv = 1.0;
    const double d = a2 / (std::numbers::pi * std::pow(nh * nh * (a2 - 1) + 1, 2.0));
    const double vis =
        0.5 / (nl * std::sqrt(a2 + (1 - a2) * nv * nv) + nv * std::sqrt(a2 + (1 - a2) * nl * nl));
    return std::numbers::pi * d * vis * nl;
}

// The classic lobes at the same angles: k1 (R.V)^s1 (R.V = N.L at normal view) and the tail.
double firstLobe(double roughness, double halfAngle) {
    const float s = shininessFromRoughness(float(roughness));
    return specularLobeScale(s) * std::pow(std::cos(2 * halfAngle), double(s));
}

double bothLobes(const TailTable& table, double roughness, double halfAngle) {
    const auto [k2, s2] = table.at(roughness);
    return firstLobe(roughness, halfAngle) + k2 * std::pow(std::cos(halfAngle), s2);
}

// The largest |ln(lobes / GGX)| for half angles in [from, to] degrees.
template <typename Lobes>
double worstLogRatio(double roughness, double fromDegrees, double toDegrees, Lobes lobes) {
    double worst = 0.0;
    for (double deg = fromDegrees; deg <= toDegrees + 1e-9; deg += 0.25) {
        const double t = deg * std::numbers::pi / 180.0;
        worst = std::max(
            worst, std::abs(std::log(std::max(lobes(roughness, t), 1e-300) / ggx(roughness, t))));
    }
    return worst;
}

} // namespace

TEST_CASE("tail lobe: GGX within a factor 3.5 at every half angle 0-40 deg, roughness 0.25-0.6") {
    const TailTable table = readTable();
    auto two = [&](double r, double t) { return bothLobes(table, r, t); };
    for (double r : {0.25, 0.3, 0.35, 0.4, 0.45, 0.5, 0.6, 0.275, 0.425}) {
        CAPTURE(r);
        CHECK(worstLogRatio(r, 0.0, 40.0, two) < std::log(3.5));
    }
}

TEST_CASE("tail lobe: smooth metals (roughness 0.13-0.2) within a factor 4 from 10 to 35 deg") {
    // Below 10 degrees the first lobe has fallen off and the broad tail lobe has not yet taken
    // over: the dip the docs' plot shows (down to 0.07 of GGX at 5 degrees, roughness 0.15).
    const TailTable table = readTable();
    auto two = [&](double r, double t) { return bothLobes(table, r, t); };
    for (double r : {0.13, 0.15, 0.175, 0.2}) {
        CAPTURE(r);
        CHECK(worstLogRatio(r, 10.0, 35.0, two) < std::log(4.0));
    }
}

TEST_CASE("tail lobe: one lobe alone is below 1e-4 of GGX at 20 deg up to roughness 0.3") {
    const TailTable table = readTable();
    for (double r : {0.13, 0.2, 0.25, 0.3}) {
        CAPTURE(r);
        const double t = 20.0 * std::numbers::pi / 180.0;
        CHECK(firstLobe(r, t) < 1e-4 * ggx(r, t));
        CHECK(bothLobes(table, r, t) > 0.25 * ggx(r, t));
    }
}

TEST_CASE("tail lobe: adds at most 4% to the peak and nothing from roughness 0.65 up") {
    const TailTable table = readTable();
    for (int i = 0; i <= 20; ++i) {
        const double r = i / 20.0;
        CAPTURE(r);
        const double k1 = specularLobeScale(shininessFromRoughness(float(r)));
        const double k2 = table.at(r).first;
        CHECK(k2 >= 0.0);
        CHECK(k2 <= 0.04 * k1 + 1e-12);
        if (r >= 0.65 - 1e-9)
            CHECK(k2 == 0.0);
    }
}
