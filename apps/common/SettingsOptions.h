#pragma once
// The render settings as CLI11 options, one per settings-schema entry (render/core/
// SettingsSchema.h), so penumbra-render and penumbra-view accept the same flags with the same
// ranges, choices and messages. Values out of range fail with the schema's message through
// CLI11 ("--shadow-size: shadows.mapSize = 0 is outside 1..8192"), hence exit code 2.
//
//     RenderSettings settings;
//     addSettingOptions(app, settings);          // --preset, --pcf, --no-shadows, ...
//     if (std::optional<int> exitCode = parseCommandLine(app, argc, argv)) return *exitCode;

#include "render/core/RenderPresets.h"
#include "render/core/SettingsSchema.h"

#include <CLI/CLI.hpp>

#include <set>
#include <string>
#include <vector>

namespace penumbra {

inline constexpr const char* kSettingsOptionGroup = "Render settings";

namespace settings_options {

// The schema's range check as a CLI11 validator; text that is no number is left to CLI11's
// conversion ("Could not convert").
inline CLI::Validator rangeValidator(const Setting& setting) {
    return CLI::Validator(
        [&setting](std::string& text) -> std::string {
            try {
                size_t used = 0;
                const double value = std::stod(text, &used);
                return used == text.size() ? setting.rangeError(value) : std::string();
            } catch (const std::exception&) {
                return {};
            }
        },
        setting.allowed());
}

inline std::vector<std::string> choiceNames(const Setting& setting) {
    std::vector<std::string> names;
    for (const SettingChoice& c : setting.choices)
        names.push_back(c.name);
    return names;
}

// LIGHT=SIZE entries into the per-light sizes, each size in the schema's range.
inline void setPerLightSizes(const Setting& setting, RenderSettings& settings,
                             const std::vector<std::string>& entries) {
    std::vector<int>& sizes = setting.perLightSizes(settings);
    for (const std::string& entry : entries) {
        const size_t equals = entry.find('=');
        size_t light = 0;
        int size = 0;
        try {
            size_t usedLight = 0, usedSize = 0;
            if (equals == std::string::npos || entry[0] == '-')
                throw std::invalid_argument(entry);
            light = std::stoul(entry.substr(0, equals), &usedLight);
            size = std::stoi(entry.substr(equals + 1), &usedSize);
            if (usedLight != equals || usedSize != entry.size() - equals - 1)
                throw std::invalid_argument(entry);
        } catch (const std::exception&) {
            throw CLI::ValidationError(setting.cliFlag,
                                       entry + ": expected LIGHT=SIZE (e.g. 1=2048)");
        }
        if (std::string error = setting.rangeError(size); !error.empty())
            throw CLI::ValidationError(setting.cliFlag, entry + ": " + error);
        if (sizes.size() <= light)
            sizes.resize(light + 1, 0);
        sizes[light] = size;
    }
}

inline void setColour(const Setting& setting, RenderSettings& settings,
                      const std::vector<float>& values) {
    if (values.size() != 3 && !(setting.greyAllowed && values.size() == 1))
        throw CLI::ValidationError(
            setting.cliFlag,
            std::string("expected ") +
                (setting.greyAllowed ? "1 value (grey) or 3 (r g b)" : "3 values (r g b)") +
                ", got " + std::to_string(values.size()));
    const glm::vec3 c =
        values.size() == 1 ? glm::vec3(values[0]) : glm::vec3(values[0], values[1], values[2]);
    if (setting.nonNegative && (c.r < 0 || c.g < 0 || c.b < 0))
        throw CLI::ValidationError(setting.cliFlag, setting.key + " must not be negative");
    setting.setColour(settings, c);
}

inline CLI::Option* addOne(CLI::App& app, const Setting& s, RenderSettings& settings) {
    const RenderSettings defaults;
    switch (s.kind) {
    case SettingKind::Flag: {
        // The switch turns the default around (--no-shadows, --blur-separate).
        const double switched = s.get(defaults) != 0.0 ? 0.0 : 1.0;
        return app.add_flag_callback(
            s.cliFlag, [&s, &settings, switched] { s.set(settings, switched); },
            (switched != 0.0 ? "turn on: " : "turn off: ") + s.help);
    }
    case SettingKind::Integer:
        return app
            .add_option_function<int>(
                s.cliFlag, [&s, &settings](int value) { s.set(settings, value); }, s.help)
            ->check(rangeValidator(s))
            ->default_str(s.shown(defaults));
    case SettingKind::Real:
        return app
            .add_option_function<double>(
                s.cliFlag, [&s, &settings](double value) { s.set(settings, value); }, s.help)
            ->check(rangeValidator(s))
            ->default_str(s.shown(defaults));
    case SettingKind::Choice:
        return app
            .add_option_function<std::string>(
                s.cliFlag,
                [&s, &settings](const std::string& name) {
                    int value = 0;
                    if (s.choiceValue(name, value)) // IsMember has matched and spelled a name
                        s.set(settings, value);
                },
                s.help)
            ->transform(CLI::IsMember(choiceNames(s), CLI::ignore_case)) // "GRID64" -> "grid64"
            ->default_str(s.shown(defaults));
    case SettingKind::Colour:
        return app
            .add_option_function<std::vector<float>>(
                s.cliFlag,
                [&s, &settings](const std::vector<float>& values) {
                    setColour(s, settings, values);
                },
                s.help)
            ->expected(s.greyAllowed ? 1 : 3, 3)
            ->default_str(s.shown(defaults));
    case SettingKind::PerLightSizes:
        return app.add_option_function<std::vector<std::string>>(
            s.cliFlag,
            [&s, &settings](const std::vector<std::string>& entries) {
                setPerLightSizes(s, settings, entries);
            },
            s.help);
    }
    return nullptr;
}

} // namespace settings_options

// --preset and one option per schema entry with a CLI flag, except the keys in `skip` (the
// viewer's --width and --height size its window instead). They write into `settings`, which
// must outlive the parse; --preset applies while parsing, so explicit flags win over it.
inline void addSettingOptions(CLI::App& app, RenderSettings& settings,
                              const std::set<std::string>& skip = {}) {
    app.add_option_function<std::string>(
           "--preset",
           [&settings](const std::string& name) {
               settings = withPreset(settings, presetNames().at(name));
           },
           "a point of the measured speed/accuracy front: fast, balanced, accurate "
           "(docs/benchmark.md); other flags override its knobs")
        ->check(CLI::IsMember(presetNames()))
        ->trigger_on_parse()
        ->group(kSettingsOptionGroup);
    for (const Setting& s : settingsSchema())
        if (!s.cliFlag.empty() && !skip.count(s.key))
            settings_options::addOne(app, s, settings)->group(kSettingsOptionGroup);
}

// The settings flags given on the parsed command line ("--pcf", "--preset"), for modes that take
// their settings from elsewhere (--suite) to refuse them.
inline std::vector<std::string> givenSettingFlags(const CLI::App& app) {
    std::vector<std::string> given;
    for (const CLI::Option* option : app.get_options())
        if (option->get_group() == kSettingsOptionGroup && option->count() > 0)
            given.push_back(option->get_name());
    return given;
}

} // namespace penumbra
