// analogies styles: the bundled styles. analogies style make: a style folder from a painting
// (A made by smoothing it) or from a pair.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <sstream>

#include "cli/commands.hpp"
#include "cli/install_paths.hpp"
#include "cli/options.hpp"
#include "cli/printable.hpp"
#include "cli/video_options.hpp"
#include "cli/progress.hpp"
#include "engine/label_map.hpp"
#include "engine/painting_pair.hpp"
#include "io/file_roles.hpp"
#include "io/image_io.hpp"
#include "io/picture_grid.hpp"
#include "style/style_folder.hpp"

namespace analogies::cli {
namespace {

constexpr int kMinSide_px = 48;  // smaller pairs have no room for the pyramid's coarser levels

// "x,y,w,h" inside an image of `size`; throws UsageError naming what is wrong.
cv::Rect parseCrop(const std::string& text, cv::Size size, const std::string& image_path) {
    std::vector<long> v;
    if (!parseWholes(text, ',', 4, v) || *std::min_element(v.begin(), v.end()) < 0 ||
        *std::max_element(v.begin(), v.end()) > 999999999)
        throw UsageError("--crop must be x,y,w,h in whole pixels, got '" + text + "'");
    if (v[2] < 16 || v[3] < 16) throw UsageError("--crop must be at least 16x16, got '" + text + "'");
    if (v[0] + v[2] > size.width || v[1] + v[3] > size.height)
        throw UsageError("--crop " + text + " lies outside " + image_path + " (" + std::to_string(size.width) + "x" +
                         std::to_string(size.height) + ")");
    return cv::Rect(static_cast<int>(v[0]), static_cast<int>(v[1]), static_cast<int>(v[2]), static_cast<int>(v[3]));
}

// Every class's grey appears in the label map.
bool hasEveryClass(const cv::Mat& label_map, int classes) {
    const LabelClasses reading = LabelClasses::readingGreys(classes);
    std::vector<bool> seen(classes, false);
    for (auto it = label_map.begin<cv::Vec3b>(); it != label_map.end<cv::Vec3b>(); ++it)
        seen[reading.classOfGrey((*it)[0])] = true;
    return std::find(seen.begin(), seen.end(), false) == seen.end();
}

// Settings given on the command line, as style.ini keeps them: every setting a run can choose.
StyleSettings settingsFromOptions(const ArgParser& parser) {
    StyleSettings settings;
    settings.description = parser.text("--description");
    TemporalParams given;
    for (const Setting& entry : settingsTable()) {
        if (entry.scope == SettingScope::StyleFile || !parser.has(entry.option())) continue;
        readSettingOption(parser, entry, given);
        settings.set(entry.key, entry.get(given));
    }
    TemporalParams over_defaults;
    applyStyleSettings(settings, over_defaults);
    if (const std::string broken = brokenRule(over_defaults); !broken.empty()) throw UsageError(broken);
    return settings;
}

// Every bundled style over the first `frames` frames of a clip (temporal, as `video` makes them);
// the sheet keeps the first and the last of them.
cv::Mat styleSheet(const std::vector<StyleFolder>& styles, const std::vector<cv::Mat>& frames) {
    const auto pick = [&](const std::vector<cv::Mat>& all) { return std::vector<cv::Mat>{all.front(), all.back()}; };
    std::vector<PictureColumn> columns{{"input", pick(frames)}};
    ProgressLine progress("styles", static_cast<int>(styles.size()));
    for (size_t i = 0; i < styles.size(); ++i) {
        const StyleFolder& style = styles[i];
        TemporalParams params;
        applyStyleSettings(style.settings, params);
        TemporalSynthesizer synthesizer(readImage(style.aPath()), readImage(style.aPrimePath()), params);
        std::vector<cv::Mat> outputs;
        for (const cv::Mat& frame : frames) outputs.push_back(synthesizer.process(frame).output);
        columns.push_back({style.name, pick(outputs)});
        progress.update(static_cast<int>(i + 1), style.name);
    }
    progress.finish(static_cast<int>(styles.size()), "");
    return pictureGrid(columns, {"frame 0", "frame " + std::to_string(frames.size() - 1)});
}

int listStyles(const std::vector<std::string>& args) {
    ArgParser parser("analogies styles [--sheet OUT.png [-i CLIP] [--frames N] [--size WxH]]",
                     "Lists the bundled styles (share/analogies/styles, or $ANALOGIES_STYLES), a line each. With\n"
                     "--sheet, runs each over a clip and writes the first and last frame through every style as\n"
                     "one image (a texture-by-numbers style gets the clip's label maps).");
    parser.file("--sheet", "OUT.png", "write the style sheet here", Dash::Refused)
        .file("-i", "CLIP", "the clip for --sheet (default: the bundled demo clip; - reads y4m from stdin)",
              Dash::Stdio)
        .option("--frames", "N", "frames each style runs over, 1-1000 (default 30)")
        .option("--size", "WxH", "working size (default 320x240)");
    if (!parser.parse(args)) return 0;
    const bool sheet = parser.has("--sheet");
    for (const char* option : {"-i", "--frames", "--size"})
        if (!sheet && parser.has(option)) throw UsageError(std::string(option) + " goes with --sheet");
    const int frame_count = parser.integer("--frames", 30, 1, 1000);
    const cv::Size size = readSize(parser, "--size", {320, 240});
    const std::string clip = parser.has("-i") || !sheet ? parser.text("-i") : demoClip();
    std::error_code ec;
    if (!std::filesystem::is_directory(stylesRoot(), ec))
        throw IoError(stylesRoot() + ": the styles folder does not exist (or is not a folder; see ANALOGIES_STYLES)");
    const StyleListing listing = listStyleFolders({stylesRoot()});
    if (sheet) {
        FileRoles roles;
        roles.input("-i", clip).output("--sheet", parser.text("--sheet"), OutputKind::Image);
        for (const StyleFolder& s : listing.styles) roles.style(s.dir, s.aPath(), s.aPrimePath());
        roles.check();
    }
    // Before anything is said: `analogies` hands a clip to analogies-full, which says it all again.
    const std::vector<cv::Mat> frames = sheet ? readClip(clip, frame_count, size) : std::vector<cv::Mat>();
    for (const std::string& problem : listing.problems)
        std::fprintf(stderr, "%s (left out)\n", printable(problem).c_str());
    if (listing.styles.empty()) throw IoError(stylesRoot() + ": holds no style folder");
    for (const StyleFolder& s : listing.styles)
        std::printf("  %-20s %s%s\n", s.name.c_str(), s.settings.description.c_str(),
                    s.name == kDefaultStyle ? " (the default)" : "");
    if (!sheet) return 0;
    writeImage(parser.text("--sheet"), styleSheet(listing.styles, frames));
    std::printf("%s: %zu styles, frames 0 and %zu\n", parser.text("--sheet").c_str(), listing.styles.size(),
                frames.size() - 1);
    return 0;
}

int makeStyle(const std::vector<std::string>& args) {
    ArgParser parser("analogies style make (--painting P.jpg | --a A.png --ap Ap.png) -o DIR [options]",
                     "Writes a style folder (A.png, Ap.png, style.ini, thumb.png, NOTICE.md) that --style DIR uses.\n"
                     "From a painting alone, A is the painting smoothed (--smooth); with --labels K it is instead\n"
                     "the painting's label map in K classes, for texture by numbers on label videos. The settings\n"
                     "options are written to style.ini; from a painting, --structure is on unless --labels is given.");
    parser.file("--painting", "P.jpg", "the painting: A' (A is made from it)", Dash::Refused)
        .file("--a", "A.png", "the unfiltered example, with --ap", Dash::Refused)
        .file("--ap", "Ap.png", "the filtered example, with --a", Dash::Refused)
        .file("-o", "DIR", "the style folder to write", Dash::Refused)
        .flag("--force", "replace the style files of a folder that exists")
        .option("--crop", "x,y,w,h", "use this part of the painting (or of both A and A')")
        .option("--max-side", "N",
                "scale down to this long side, 64-4096 (default " + std::to_string(kPaintingMaxSide_px) + ")")
        .option("--smooth", "KIND", "how A is made from the painting: median (default), gaussian, bilateral, meanshift")
        .option("--radius", "R",
                "the smoothing's radius in pixels, 1-50 (default " + std::to_string(kStrokeRadius_px) + ")")
        .flag("--stretch", "stretch the painting's tones to black and white first (pale scans)")
        .option("--labels", "K", "A = the painting's label map in K luminance classes, 2-16 (texture by numbers)")
        .option("--description", "TEXT", "the style's one line in analogies styles");
    for (const Setting& entry : settingsTable())  // written to style.ini
        if (entry.scope != SettingScope::StyleFile) addSettingOption(parser, entry);
    if (!parser.parse(args)) return 0;
    const std::string dir = folderName(parser.required("-o"));
    const std::string description = parser.text("--description");
    if (description.find_first_of("\n\r#") != std::string::npos)
        throw UsageError("--description must be one line without '#' (style.ini's comments), got '" + description +
                         "'");
    const bool painting = parser.has("--painting");
    if (painting == (parser.has("--a") || parser.has("--ap")))
        throw UsageError("give either --painting P or --a A --ap Ap");
    if (!painting && !(parser.has("--a") && parser.has("--ap"))) throw UsageError("--a and --ap go together");
    if (!painting &&
        (parser.has("--smooth") || parser.has("--radius") || parser.has("--labels") || parser.has("--stretch")))
        throw UsageError(
            "--smooth, --radius, --stretch and --labels make A from a --painting; with --a/--ap, A is given");
    if (parser.has("--labels") && (parser.has("--smooth") || parser.has("--radius")))
        throw UsageError("--labels makes A a label map: --smooth and --radius do not apply");
    const int max_side = parser.integer("--max-side", kPaintingMaxSide_px, 64, 4096);
    const int radius = parser.integer("--radius", kStrokeRadius_px, 1, 50);
    const int labels = parser.integer("--labels", 0, 2, 16);
    Smoothing smoothing = Smoothing::Median;
    try {
        if (parser.has("--smooth")) smoothing = smoothingFromName(parser.text("--smooth"));
    } catch (const std::invalid_argument& e) {
        throw UsageError(std::string("--smooth: ") + e.what());
    }
    StyleSettings settings = settingsFromOptions(parser);
    if (labels) {
        settings.set("labels", labels);
        if (!settings.value("remap")) settings.set("remap", 0);  // label greys are labels, not tones to match
    }
    if (painting && !labels) addPaintingDefaults(settings);
    // The inputs before the checks, as in `image` (cmd_image.cpp).
    const std::string source = painting ? parser.text("--painting") : parser.text("--ap");
    NewStyle style;
    style.a_prime = readImage(source);
    cv::Mat a = painting ? cv::Mat() : readImage(parser.text("--a"));
    FileRoles roles;
    roles.input("--painting", parser.text("--painting"))
        .input("--a", parser.text("--a"))
        .input("--ap", parser.text("--ap"));
    roles.output("-o", dir, OutputKind::Folder);
    for (const char* file : {"A.png", "Ap.png", "style.ini", "thumb.png", "NOTICE.md"})
        roles.output("-o", dir + "/" + file, OutputKind::Inside);
    roles.check();
    checkStyleFolderWritable(dir, parser.has("--force"));

    if (!painting && a.size() != style.a_prime.size())
        throw IoError(parser.text("--ap") + ": A' differs in size from A (" + parser.text("--a") + ")");
    if (parser.has("--crop")) {
        const cv::Rect crop = parseCrop(parser.text("--crop"), style.a_prime.size(), source);
        style.a_prime = style.a_prime(crop).clone();
        if (!a.empty()) a = a(crop).clone();
    }
    style.a_prime = fitLongSide(style.a_prime, max_side);
    if (std::min(style.a_prime.cols, style.a_prime.rows) < kMinSide_px)
        throw IoError(source + ": " + std::to_string(style.a_prime.cols) + "x" + std::to_string(style.a_prime.rows) +
                      " once scaled to --max-side " + std::to_string(max_side) + ": a style needs at least " +
                      std::to_string(kMinSide_px) + " px on its short side (crop it, or raise --max-side)");
    if (parser.has("--stretch")) style.a_prime = stretchTones(style.a_prime);
    std::string how_a;
    if (!painting) {
        style.a = fitLongSide(a, max_side);
        how_a = "given (" + parser.text("--a") + ")";
    } else if (labels) {
        style.a = labelMap(style.a_prime, fitLabelClasses(style.a_prime, labels));
        if (!hasEveryClass(style.a, labels))
            throw IoError(source + ": has too few tones for " + std::to_string(labels) +
                          " label classes (a flat or "
                          "nearly flat image); try fewer --labels");
        how_a = "the painting's label map: " + std::to_string(labels) + " luminance classes of equal area";
    } else {
        style.a = smoothPainting(style.a_prime, smoothing, radius);
        how_a = "the painting smoothed: " + smoothingNames()[static_cast<int>(smoothing)] + ", radius " +
                std::to_string(radius) + " px";
    }
    if (parser.has("--crop")) how_a += "; crop " + parser.text("--crop") + " of the source";
    if (parser.has("--stretch")) how_a += "; the painting's tones stretched to black and white (A' too)";
    style.settings = settings;
    style.notice =
        noticeTemplate(std::filesystem::path(dir).filename().string(), source + " (where the file came from)", how_a);
    writeStyleFolder(dir, style, parser.has("--force"));
    std::printf("%s: style %dx%d (%s); use it with --style '%s'\n", printable(dir).c_str(), style.a.cols, style.a.rows,
                how_a.c_str(),
                dir.find('/') == std::string::npos ? printable("./" + dir).c_str() : printable(dir).c_str());
    return 0;
}

}  // namespace

int runStyles(const std::vector<std::string>& args) { return listStyles(args); }

int runStyle(const std::vector<std::string>& args) {
    if (args.empty() || args[0] == "--help") {
        std::printf("usage: analogies style make [options]   (analogies style make --help)\n");
        return args.empty() ? 2 : 0;
    }
    if (args[0] == "make") return makeStyle({args.begin() + 1, args.end()});
    throw UsageError("unknown style command '" + args[0] + "' (known: make)");
}

}  // namespace analogies::cli
