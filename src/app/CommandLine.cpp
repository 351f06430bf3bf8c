// SPDX-License-Identifier: MIT
#include "app/CommandLine.h"

#include "penumbra/core/ParameterRegistry.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <string_view>
#include <system_error>

namespace penumbra {

namespace {

enum class Flag {
    Scene,
    Headless,
    Size,
    Frames,
    Time,
    Screenshot,
    Ui,
    Validation,
    Device,
    Set,
    ListScenes,
    ListDevices,
    Bench,
    Out,
    Quick,
    SaveProfile,
    Help,
};

struct FlagInfo {
    Flag flag;
    std::string_view name;
    std::string_view valueName; // empty: the flag takes no value
    bool once;                  // giving it twice is an error
    std::string_view description;
};

constexpr std::array kFlags = {
    FlagInfo{Flag::Scene, "--scene", "NAME|FILE", true,
             "built-in scene (see --list-scenes) or a .json/.gltf/.glb file (default: default)"},
    FlagInfo{Flag::Headless, "--headless", "", false, "render offscreen without opening a window"},
    FlagInfo{Flag::Size, "--size", "WxH", true, "window or render size in pixels, each 1..16384 (default: 1280x720)"},
    FlagInfo{Flag::Frames, "--frames", "N", true, "render N frames (1..10000000), then exit"},
    FlagInfo{Flag::Time, "--time", "SECONDS", true, "fixed clock: frame k is simulated at SECONDS + k/60 (reproducible images)"},
    FlagInfo{Flag::Screenshot, "--screenshot", "FILE.png", true, "save the last rendered frame as a PNG file"},
    FlagInfo{Flag::Ui, "--ui", "", false, "show the editor UI"},
    FlagInfo{Flag::Validation, "--validation", "", false, "enable the Vulkan validation layers"},
    FlagInfo{Flag::Device, "--device", "SUBSTRING", true, "use the first GPU whose name contains SUBSTRING"},
    FlagInfo{Flag::Set, "--set", "KEY=VALUE", false, "set a parameter, e.g. shadow.resolution=2048 (repeatable)"},
    FlagInfo{Flag::ListScenes, "--list-scenes", "", false, "print the built-in scene names and exit"},
    FlagInfo{Flag::ListDevices, "--list-devices", "", false, "print the available GPUs and exit"},
    FlagInfo{Flag::Bench, "--bench", "EXPERIMENT", true, "run a speed-against-accuracy sweep (--bench list names them)"},
    FlagInfo{Flag::Out, "--out", "DIR", true, "folder for --bench results: EXPERIMENT.csv and EXPERIMENT.png"},
    FlagInfo{Flag::Quick, "--quick", "", false, "--bench: a small subset of the sweep (seconds, for smoke tests)"},
    FlagInfo{Flag::SaveProfile, "--save-profile", "", false,
             "--bench quality: store the measured choices as this device's quality profile for quality.auto"},
    FlagInfo{Flag::Help, "--help", "", false, "print this help and exit (also -h)"},
};

std::string concat(std::initializer_list<std::string_view> parts) {
    std::string out;
    for (std::string_view part : parts) out.append(part);
    return out;
}

std::string quoted(std::string_view text) {
    return concat({"'", text, "'"});
}

Error flagError(const FlagInfo& info, std::string_view why) {
    return Error{concat({info.name, ": ", why})};
}

bool startsWith(std::string_view text, std::string_view prefix) {
    return text.substr(0, prefix.size()) == prefix;
}

bool endsWithIgnoreCase(std::string_view text, std::string_view suffix) {
    if (text.size() < suffix.size()) return false;
    std::string_view tail = text.substr(text.size() - suffix.size());
    return std::equal(tail.begin(), tail.end(), suffix.begin(), [](char a, char b) {
        auto lower = [](char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; };
        return lower(a) == lower(b);
    });
}

const FlagInfo* findFlag(std::string_view name) {
    auto it = std::find_if(kFlags.begin(), kFlags.end(), [name](const FlagInfo& f) { return f.name == name; });
    return it == kFlags.end() ? nullptr : &*it;
}

Error unknownFlag(std::string_view name) {
    const FlagInfo* nearest = nullptr;
    size_t bestDistance = std::max<size_t>(2, name.size() / 3) + 1;
    for (const FlagInfo& info : kFlags) {
        size_t distance = editDistance(name, info.name);
        if (distance < bestDistance) {
            bestDistance = distance;
            nearest = &info;
        }
    }
    std::string message = concat({"unknown flag ", quoted(name)});
    if (nearest != nullptr)
        message += concat({" (did you mean ", nearest->name, "?)"});
    else
        message += " (see --help)";
    return Error{std::move(message)};
}

// Parses all of `text` as an unsigned decimal; false on anything else. Sets `overflow` when it is
// well-formed but does not fit.
bool parseUnsigned(std::string_view text, uint64_t& out, bool& overflow) {
    overflow = false;
    const char* end = text.data() + text.size();
    auto [ptr, ec] = std::from_chars(text.data(), end, out);
    if (text.empty() || ptr != end) return false;
    if (ec == std::errc::result_out_of_range) {
        overflow = true;
        out = std::numeric_limits<uint64_t>::max();
        return true;
    }
    return ec == std::errc{};
}

Status parseDimension(const FlagInfo& info, std::string_view what, std::string_view part, std::string_view text,
                      uint32_t& out) {
    uint64_t value = 0;
    bool overflow = false;
    if (!parseUnsigned(part, value, overflow))
        return flagError(info, quoted(text) + " is not WIDTHxHEIGHT (e.g. 1280x720)");
    if (overflow || value < 1 || value > kMaxImageDimension)
        return flagError(info, concat({what, " ", part, " in ", quoted(text), " is out of range 1..",
                                       std::to_string(kMaxImageDimension)}));
    out = static_cast<uint32_t>(value);
    return Status::success();
}

Status parseSize(const FlagInfo& info, std::string_view text, CommandLineOptions& options) {
    size_t x = text.find_first_of("xX");
    if (x == std::string_view::npos) return flagError(info, quoted(text) + " is not WIDTHxHEIGHT (e.g. 1280x720)");
    uint32_t width = 0, height = 0;
    if (Status s = parseDimension(info, "width", text.substr(0, x), text, width); !s) return s;
    if (Status s = parseDimension(info, "height", text.substr(x + 1), text, height); !s) return s;
    options.width = width;
    options.height = height;
    options.sizeGiven = true;
    return Status::success();
}

Status parseFrames(const FlagInfo& info, std::string_view text, CommandLineOptions& options) {
    uint64_t value = 0;
    bool overflow = false;
    if (!parseUnsigned(text, value, overflow)) return flagError(info, quoted(text) + " is not a positive integer");
    if (overflow || value < 1 || value > kMaxFrames)
        return flagError(info, concat({text, " is out of range 1..", std::to_string(kMaxFrames)}));
    options.frames = static_cast<uint32_t>(value);
    return Status::success();
}

Status parseTime(const FlagInfo& info, std::string_view text, CommandLineOptions& options) {
    std::string_view digits = text;
    if (digits.size() > 1 && digits[0] == '+' && digits[1] != '-' && digits[1] != '+') digits.remove_prefix(1);
    double value = 0.0;
    const char* end = digits.data() + digits.size();
    auto [ptr, ec] = std::from_chars(digits.data(), end, value, std::chars_format::general);
    if (ptr != end || ec != std::errc{} || !std::isfinite(value))
        return flagError(info, quoted(text) + " is not a finite number of seconds");
    options.time = value;
    return Status::success();
}

Status parseScene(const FlagInfo& info, std::string_view text, CommandLineOptions& options) {
    size_t slash = text.find_last_of("/\\");
    std::string_view fileName = slash == std::string_view::npos ? text : text.substr(slash + 1);
    size_t dot = fileName.rfind('.');
    if (dot != std::string_view::npos && dot > 0) {
        std::string_view extension = fileName.substr(dot);
        if (!endsWithIgnoreCase(extension, ".json") && !endsWithIgnoreCase(extension, ".gltf") &&
            !endsWithIgnoreCase(extension, ".glb"))
            return flagError(info, quoted(text) + " is not a scene name or a .json, .gltf or .glb file");
    }
    options.scene = std::string(text);
    return Status::success();
}

Status parseScreenshot(const FlagInfo& info, std::string_view text, CommandLineOptions& options) {
    if (text.size() <= 4 || !endsWithIgnoreCase(text, ".png"))
        return flagError(info, quoted(text) + " must be a file name ending in .png");
    options.screenshot = std::string(text);
    return Status::success();
}

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
    return s;
}

Status parseSet(const FlagInfo& info, std::string_view text, CommandLineOptions& options) {
    size_t equals = text.find('=');
    if (equals == std::string_view::npos)
        return flagError(info, quoted(text) + " is not KEY=VALUE (e.g. --set shadow.resolution=2048)");
    std::string_view key = trim(text.substr(0, equals));
    if (key.empty()) return flagError(info, quoted(text) + " has an empty key (expected KEY=VALUE)");
    options.sets.emplace_back(std::string(key), std::string(trim(text.substr(equals + 1))));
    return Status::success();
}

Status apply(const FlagInfo& info, std::string_view value, CommandLineOptions& options) {
    switch (info.flag) {
    case Flag::Scene: return parseScene(info, value, options);
    case Flag::Headless: options.headless = true; break;
    case Flag::Size: return parseSize(info, value, options);
    case Flag::Frames: return parseFrames(info, value, options);
    case Flag::Time: return parseTime(info, value, options);
    case Flag::Screenshot: return parseScreenshot(info, value, options);
    case Flag::Ui: options.ui = true; break;
    case Flag::Validation: options.validation = true; break;
    case Flag::Device: options.device = std::string(value); break;
    case Flag::Set: return parseSet(info, value, options);
    case Flag::ListScenes: options.listScenes = true; break;
    case Flag::ListDevices: options.listDevices = true; break;
    case Flag::Bench: options.bench = std::string(value); break;
    case Flag::Out: options.out = std::string(value); break;
    case Flag::Quick: options.quick = true; break;
    case Flag::SaveProfile: options.saveProfile = true; break;
    case Flag::Help: options.help = true; break;
    }
    return Status::success();
}

} // namespace

Result<CommandLineOptions> parseCommandLine(int argc, const char* const* argv) {
    CommandLineOptions options;
    std::array<std::optional<std::string>, kFlags.size()> firstValue;
    for (int i = 1; i < argc; ++i) {
        std::string_view arg = argv[i] != nullptr ? argv[i] : "";
        if (arg == "-h") arg = "--help";
        if (arg.size() < 2 || arg[0] != '-')
            return Error{concat({"unexpected argument ", quoted(arg), " at position ", std::to_string(i),
                                 " (options start with --; a scene is chosen with --scene NAME)"})};

        size_t equals = arg.find('=');
        std::string_view name = arg.substr(0, equals);
        const FlagInfo* info = startsWith(name, "--") ? findFlag(name) : nullptr;
        if (info == nullptr) return unknownFlag(name);

        std::string_view value;
        if (info->valueName.empty()) {
            if (equals != std::string_view::npos)
                return flagError(*info, concat({"takes no value (got ", quoted(arg), ")"}));
        } else if (equals != std::string_view::npos) {
            value = arg.substr(equals + 1);
            if (value.empty()) return flagError(*info, concat({"empty value (expected ", info->valueName, ")"}));
        } else if (i + 1 < argc && argv[i + 1] != nullptr && !startsWith(argv[i + 1], "--")) {
            value = argv[++i];
            if (value.empty()) return flagError(*info, concat({"empty value (expected ", info->valueName, ")"}));
        } else {
            return flagError(*info, concat({"missing value (expected ", info->valueName, ")"}));
        }

        size_t slot = static_cast<size_t>(info - kFlags.data());
        if (info->once && firstValue[slot])
            return flagError(*info,
                             concat({"given twice (first ", quoted(*firstValue[slot]), ", then ", quoted(value), ")"}));
        firstValue[slot] = std::string(value);

        if (Status status = apply(*info, value, options); !status) return status.error();
    }
    if (options.saveProfile && options.bench != "quality")
        return Error{"--save-profile: only --bench quality writes a quality profile"};
    return options;
}

std::string commandLineUsage() {
    std::string usage =
        "Usage: penumbra [--scene NAME|FILE.json|FILE.gltf|FILE.glb] [--headless] [--size WxH] [--frames N]\n"
        "                [--time SECONDS] [--screenshot FILE.png] [--ui] [--validation] [--device SUBSTRING]\n"
        "                [--set KEY=VALUE]... [--list-scenes] [--list-devices] [--help]\n"
        "\n"
        "Options (a value may follow as \"--flag value\" or \"--flag=value\"):\n";
    size_t column = 0;
    for (const FlagInfo& info : kFlags) column = std::max(column, info.name.size() + 1 + info.valueName.size());
    for (const FlagInfo& info : kFlags) {
        std::string left = info.valueName.empty() ? std::string(info.name) : concat({info.name, " ", info.valueName});
        usage += concat({"  ", left, std::string(column - left.size() + 2, ' '), info.description, "\n"});
    }
    usage +=
        "\n"
        "Exit codes:\n"
        "  0  success\n"
        "  1  runtime failure (no usable GPU, rendering or screenshot failed)\n"
        "  2  bad arguments or bad input (unknown flag, bad value, unknown --set key, rejected --set value,\n"
        "     unknown scene, no device matching --device); the message says what and where\n"
        "  3  the validation layer (--validation) reported at least one message\n"
        "\n"
        "Examples:\n"
        "  penumbra --scene default --ui\n"
        "  penumbra --scene terrain --size 1920x1080 --set tonemap.operator=reinhard\n"
        "  penumbra --headless --frames 1 --time 2.5 --screenshot out.png\n"
        "  penumbra --list-devices\n";
    return usage;
}

} // namespace penumbra
