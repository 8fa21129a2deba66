#pragma once
// The programs' one rule for command-line errors: CLI11's own message on stderr and exit code 2
// (a usage error, as POSIX tools do), instead of CLI11's internal numbers (105, 109, ...);
// --help and --version print to stdout and exit 0.
//
//     if (std::optional<int> exitCode = penumbra::parseCommandLine(app, argc, argv))
//         return *exitCode;

#include <CLI/CLI.hpp>

#include <optional>

namespace penumbra {

inline constexpr int kUsageErrorExitCode = 2;

// Parses the arguments; nullopt to go on, or the code main() should return.
[[nodiscard]] inline std::optional<int> parseCommandLine(CLI::App& app, int argc, char** argv) {
    try {
        app.parse(argc, argv);
        return std::nullopt;
    } catch (const CLI::ParseError& error) {
        // app.exit prints the help, the version or the error the way CLI11 formats them.
        return app.exit(error) == 0 ? 0 : kUsageErrorExitCode;
    }
}

} // namespace penumbra
