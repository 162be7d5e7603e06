// analogies video: a whole clip through the temporal synthesizer, frame by frame.
#include <algorithm>
#include <atomic>
#include <climits>
#include <cstdio>
#include <optional>
#include <sstream>

#include "cli/commands.hpp"
#include "cli/interrupt.hpp"
#include "cli/keyframe_files.hpp"
#include "cli/options.hpp"
#include "cli/printable.hpp"
#include "cli/video_options.hpp"
#include "cli/progress.hpp"
#include "cli/summary.hpp"
#include "engine/keyframes.hpp"
#include "engine/temporal_synthesizer.hpp"
#include "engine/timing.hpp"
#include "engine/workers.hpp"
#include "io/file_roles.hpp"
#include "io/frame_spool.hpp"
#include "io/image_io.hpp"
#include "io/mode_map.hpp"
#include "io/picture_grid.hpp"
#include "io/video_io.hpp"
#include "video/frame_queues.hpp"

namespace analogies::cli {
namespace {

std::string csvHeader(int levels) {
    std::string header =
        "frame,first,cut,total_ms,build_ms,motion_ms,synthesis_ms,copy,shortcut,full,first_frame,"
        "finest_copy,finest_shortcut,finest_full,output_ms";
    for (int l = 1; l <= levels; ++l)
        header += ",l" + std::to_string(l) + "_motion_ms,l" + std::to_string(l) + "_synthesis_ms";
    return header + "\n";
}

// output_ms: B' made at the output's size (outputAt) on the writing thread, beside total_ms.
std::string csvRow(const FrameStats& s, double output_ms) {
    std::ostringstream row;
    const auto all = s.modePixels();
    const auto finest = s.finestModePixels();
    long total = 0, finest_total = 0;
    for (int m = 0; m < kPixelModes; ++m) {
        total += all[m];
        finest_total += finest[m];
    }
    auto share = [](long part, long whole) { return whole ? static_cast<double>(part) / whole : 0.0; };
    row.setf(std::ios::fixed);
    row.precision(4);
    row << s.frame << ',' << (s.first ? 1 : 0) << ',' << (s.cut ? 1 : 0) << ',' << s.total_ms << ',' << s.build_ms
        << ',' << s.motion_ms << ',' << s.synthesis_ms;
    for (PixelMode m : {PixelMode::Copy, PixelMode::Shortcut, PixelMode::Full, PixelMode::FirstFrame})
        row << ',' << share(all[static_cast<int>(m)], total);
    for (PixelMode m : {PixelMode::Copy, PixelMode::Shortcut, PixelMode::Full})
        row << ',' << share(finest[static_cast<int>(m)], finest_total);
    row << ',' << output_ms;
    for (const LevelStats& l : s.levels) row << ',' << l.motion_ms << ',' << l.synthesis_ms;
    return row.str() + "\n";
}

ProgressFields modeFields(const FrameStats& s) {
    auto share = [&](double value) {
        char text[16];
        std::snprintf(text, sizeof text, "%.4f", value);
        return std::string(text);
    };
    return {{"copy", share(s.modeShare(PixelMode::Copy))},
            {"shortcut", share(s.modeShare(PixelMode::Shortcut))},
            {"full", share(s.modeShare(PixelMode::Full) + s.modeShare(PixelMode::FirstFrame))},
            {"frame_ms", share(s.total_ms)}};
}

std::string modeNote(const FrameStats& s) {
    char note[96];
    std::snprintf(note, sizeof note, "copy %2.0f%% shortcut %2.0f%% full %2.0f%%", 100 * s.modeShare(PixelMode::Copy),
                  100 * s.modeShare(PixelMode::Shortcut),
                  100 * (s.modeShare(PixelMode::Full) + s.modeShare(PixelMode::FirstFrame)));
    return note;
}

// A frame at the working size, with the lines to say before it is used.
struct ReadFrame {
    cv::Mat frame;
    std::vector<std::string> notes;
};

void sayNotes(const std::vector<std::string>& notes) {
    for (const std::string& note : notes) std::fprintf(stderr, "\n%s\n", printable(note).c_str());
}

// A frame in and its result, said (progress, statistics, contact sheet) once it is written.
struct MadeFrame {
    cv::Mat input;
    FrameResult result;
    double output_ms = 0;  // outputAt's time; 0 where the output is the working size
};

}  // namespace

int runVideo(const std::vector<std::string>& args) {
    ArgParser parser(
        "analogies video (--a A.png --ap Ap.png | --style NAME | --keyframes FOLDER) -i INPUT -o OUTPUT "
        "[options]",
        "Stylizes a video (any file FFmpeg reads, an image sequence such as frames/%04d.png, or y4m\n"
        "from a pipe) with the seed paper's temporal coherence. OUTPUT: .mp4 (H.264), .mkv/.avi\n"
        "(lossless FFV1), .y4m, a numbered sequence (out/%05d.png), or - (y4m to stdout; messages\n"
        "go to stderr). A reader of stdout that goes away ends the run, keeping what was sent (exit 141).");
    addStyleOptions(parser);
    addKeyframeOptions(parser);
    parser.file("-i", "INPUT", "the video to stylize; - reads y4m from stdin (ffmpeg -f yuv4mpegpipe -)", Dash::Stdio)
        .file("-o", "OUTPUT", "where to write the stylized video: a file, out/%05d.png, or - for y4m to stdout",
              Dash::Stdio);
    addTemporalOptions(parser);
    addStyleCacheOption(parser);
    parser
        .option(
            "--size", "WxH",
            "working size: frames are synthesised at this size (default: the output's, at most 640 on the long side)")
        .option("--output-size", "WxH",
                "the output's size (default: --size, or the input's); above the working size, the painting's "
                "own detail fills it")
        .option("--frames", "N", "stop after N frames (default: all)")
        .file("--stats", "stats.csv", "per-frame statistics: times per stage and level, mode shares (- : stdout)",
              Dash::Stdio)
        .file("--save-modes", "modes.mkv",
              "the finest level's search mode per pixel as a colour video, lossless "
              "(.mkv, .avi or a .png sequence)",
              Dash::Refused)
        .file("--contact-sheet", "sheet.png", "four frames, input beside output, as one image", Dash::Refused)
        .flag("--no-audio", "leave the input's audio out (by default every audio stream is kept, cut to the frames)");
    addProgressOption(parser);
    if (!parser.parse(args)) return 0;
    installInterruptHandler();  // from the start: a signal during the set-up ends the run as cleanly
    const std::string input = parser.required("-i"), output = parser.required("-o");
    if (output == "-") stdoutForFrames();
    const bool keyed = hasKeyframes(parser);
    if (keyed && (parser.has("--style") || parser.has("--a") || parser.has("--ap")))
        throw UsageError("keyframes are the example pairs: give --keyframes/--keyframe, or --style or --a/--ap");
    const std::vector<KeyframePainting> paintings = keyed ? keyframePaintings(parser) : std::vector<KeyframePainting>{};
    const StylePair style = keyed ? StylePair{} : loadStyle(parser);
    const TemporalParams params = readTemporalParams(parser, style.settings);
    const int max_frames = parser.integer("--frames", INT_MAX, 1, INT_MAX);
    for (const KeyframePainting& painting : paintings)
        if (painting.frame >= max_frames)
            throw UsageError(painting.path + ": paints frame " + std::to_string(painting.frame) + ", past --frames " +
                             std::to_string(max_frames) + " (frames 0 to " + std::to_string(max_frames - 1) +
                             " are made): give a larger --frames");
    FileRoles roles;
    for (const KeyframePainting& painting : paintings) roles.input("--keyframe", painting.path);
    roles.input("-i", input)
        .style(style.dir, style.a_path, style.a_prime_path)
        .output("-o", output, OutputKind::Video)
        .output("--style-cache", styleCacheFolder(parser), OutputKind::Inside)
        .output("--save-modes", parser.text("--save-modes"), OutputKind::Video)
        .output("--stats", parser.text("--stats"), OutputKind::Text)
        .output("--contact-sheet", parser.text("--contact-sheet"), OutputKind::Image)
        .output("--progress", progressFile(parser), OutputKind::Stream)
        .check();
    if (parser.has("--save-modes"))
        requireExactFormat("--save-modes", parser.text("--save-modes"), {"the search modes' colours", 255, true});
    const bool stats_on_stdout = parser.text("--stats") == "-";
    if (stats_on_stdout && progressOnStdout(parser))
        throw UsageError("--stats - and --progress " + parser.text("--progress") + " are both stdout: give one a file");
    ProgressReport report(parser);
    // Set by the read-ahead's stop (and a failed write) and by the write-behind's abandon.
    std::atomic<bool> reading_stopped{false}, writing_abandoned{false};
    VideoReader reader(input, [&] { return interrupted() || reading_stopped; });
    const cv::Size input_size = reader.frameSize();
    // Before its sides are made even.
    requireTargetSize(parser, input,
                      readSize(parser, "--size",
                               keyed ? input_size : defaultWorkingSize(readSize(parser, "--output-size", input_size))));
    // --output-size defaults to --size, or without it to the input's size; --size to the
    // output's, at most 640 on its long side (defaultWorkingSize). Keyframed clips are written at
    // their working size.
    cv::Size size, output_size;
    if (keyed || parser.has("--size")) size = readVideoSize(parser, "--size", input_size, input);
    if (parser.has("--output-size")) output_size = readVideoSize(parser, "--output-size", input_size, input);
    if (keyed && !output_size.empty() && output_size != size)
        throw UsageError("--output-size " + parser.text("--output-size") +
                         ": keyframed clips are written at their working size (--size, or the input's)");
    if (output_size.empty())
        output_size = size.empty() ? readVideoSize(parser, "--output-size", input_size, input) : size;
    if (size.empty()) size = defaultWorkingSize(output_size);
    if (size != output_size)
        std::fprintf(stderr, "%s: synthesised at %dx%d, written at %dx%d (--size and --output-size choose others)\n",
                     printable(input).c_str(), size.width, size.height, output_size.width, output_size.height);

    const bool keep_audio = !parser.has("--no-audio") && input != "-" && !isSequencePattern(input);
    const bool audio_said = keep_audio && sinkKind(output) != SinkKind::Container;
    for (const std::string& line : streamsLeftOut(
             input, reader.file(), audio_said ? "this output holds no audio (.mkv, .mp4 or .avi keep it)" : ""))
        std::fprintf(stderr, "%s\n", printable(line).c_str());

    std::vector<Keyframe> keyframes = readPaintings(paintings, size);

    bool size_change_noted = false, irregular_rate_noted = false;
    // The next frame as the synthesis sees it (at the working size), with its notes; false at the end.
    const auto readFrame = [&](ReadFrame& next) {
        cv::Mat& frame = next.frame;
        if (!reader.read(frame)) return false;
        next.notes = reader.takeNotes();
        char note[256];
        if (frame.size() != reader.frameSize() && !size_change_noted) {
            std::snprintf(note, sizeof note, ": frame %d is %dx%d, not %dx%d: frames of a new size are scaled to %dx%d",
                          reader.framesRead() - 1, frame.cols, frame.rows, reader.frameSize().width,
                          reader.frameSize().height, size.width, size.height);
            next.notes.push_back(input + note);
            size_change_noted = true;
        }
        if (reader.irregularGapMs() > 0 && !irregular_rate_noted) {
            std::snprintf(note, sizeof note,
                          ": variable frame rate (frame %d comes %.0f ms after the one before, not "
                          "%.0f): every frame is kept once, in order, and the output plays at a "
                          "constant %.2f fps",
                          reader.framesRead() - 1, reader.irregularGapMs(), 1000.0 / reader.fps(), reader.fps());
            next.notes.push_back(input + note);
            irregular_rate_noted = true;
        }
        frame = fitFrame(frame, size);
        return true;
    };

    const std::unique_ptr<StyleCache> style_cache = openStyleCache(parser);
    std::unique_ptr<TemporalSynthesizer> synthesizer;
    // With keyframes the clip is read whole first: the runs backward from a keyframe read it out of order.
    std::unique_ptr<FrameSpool> clip, scratch;
    std::unique_ptr<KeyframeSynthesizer> keyed_synthesizer;
    if (keyed) {
        clip = std::make_unique<FrameSpool>(size, CV_8UC3, "the clip's frames");
        ProgressLine reading("reading", reader.claimedFrames(), &report);
        int frame_count = 0;
        for (ReadFrame next; frame_count < max_frames && !interrupted() && readFrame(next);) {
            sayNotes(next.notes);
            clip->put(frame_count++, next.frame);
            reading.update(frame_count, "");
        }
        reading.finish(frame_count, "");
        if (interrupted()) {
            std::printf("%s: interrupted before the first frame: nothing written\n", printable(output).c_str());
            return kInterruptedExitCode;
        }
        checkKeyframes(keyframes, paintings, *clip, frame_count, input);
        scratch = std::make_unique<FrameSpool>(size, CV_8UC(5), "the backward runs' frames");
        keyed_synthesizer =
            std::make_unique<KeyframeSynthesizer>(keyframes, params, *clip, frame_count, *scratch, style_cache.get());
    } else {
        synthesizer = std::make_unique<TemporalSynthesizer>(style.a, style.a_prime, params, style_cache.get());
    }
    VideoWriter writer(output, output_size, reader.fps(), scaledTags(reader.tags(), input_size, output_size),
                       [&] { return interrupted() || writing_abandoned; });
    std::optional<VideoWriter> modes_writer;
    if (parser.has("--save-modes")) modes_writer.emplace(parser.text("--save-modes"), size, reader.fps());
    std::string csv;
    ContactSheet sheet(4, max_frames == INT_MAX ? 10 : std::max(1, max_frames / 4));
    ProgressLine progress("video", max_frames == INT_MAX ? -1 : max_frames, &report);
    std::string spool_full;  // TMPDIR filled in a backward run after some frames were written
    // Decoding and encoding beside the synthesis: frames are read a few ahead and written a few behind.
    std::optional<ReadAhead<ReadFrame>> read_ahead;
    if (!keyed) read_ahead.emplace(readFrame, max_frames, reading_stopped);
    // The output size's B' is made with one worker, the writing thread: the synthesis has the
    // cores, and more workers would take them from its wavefront (vtest, 768x576 out: 20.2 -> 21.1
    // fps; OpenCV's resize inside keeps its own threads).
    Workers output_workers(1);
    WriteBehind<MadeFrame> write_behind(
        [&](MadeFrame& made) {
            try {
                if (made.result.output.size() != output_size) {  // beside the synthesis of the next frames
                    const Clock::time_point start = Clock::now();
                    const WorkersInUse use(output_workers);
                    made.result.output = outputAt(made.result, output_size);
                    made.output_ms = msSince(start);
                }
                writer.write(made.result.output);
                if (modes_writer) modes_writer->write(modeMapImage(made.result.modes));
            } catch (...) {
                // The synthesis may be waiting on a silent source for a frame that would not be
                // written: the read ends, and the run with it.
                reading_stopped = true;
                throw;
            }
        },
        writing_abandoned);
    int frames_made = 0, frames_said = 0;
    FrameStats last;
    std::vector<int> cut_frames;
    bool labels_made_noted = false;
    // Says the frames written since the last call, as each was said when it was written in turn.
    const auto sayWritten = [&] {
        for (const MadeFrame& made : write_behind.takeWritten()) {
            const FrameStats& stats = made.result.stats;
            if (stats.labels_made && !labels_made_noted) {
                std::fprintf(stderr,
                             "\n%s: no label map: each shot is made into one of %d classes, fitted on its "
                             "first frame (analogies labels makes one to look at)\n",
                             printable(input).c_str(), params.label_classes);
                labels_made_noted = true;
            }
            sheet.offer(stats.frame, fitFrame(made.input, output_size), made.result.output);
            if (csv.empty()) csv = csvHeader(static_cast<int>(stats.levels.size()));
            csv += csvRow(stats, made.output_ms);
            last = stats;
            ProgressFields fields = modeFields(last);
            if (last.cut) {
                cut_frames.push_back(last.frame);
                fields.emplace_back("cut_frame", std::to_string(last.frame));
            }
            progress.update(++frames_said, modeNote(last), fields, last.cut);
        }
    };
    // The next frame in and its result; false at the end.
    const auto synthesize = [&](cv::Mat& frame, FrameResult& result) {
        try {
            if (keyed_synthesizer) {
                const auto on_backward = [&](int done, int of) {
                    sayWritten();
                    progress.update(frames_said,
                                    "backward run: " + std::to_string(done) + " of " + std::to_string(of) + " frames");
                    return !interrupted();
                };
                try {
                    if (!keyed_synthesizer->next(result, on_backward)) return false;
                } catch (const DiskFullError& e) {
                    if (frames_made == 0) throw;
                    spool_full = e.what();
                    return false;
                }
                frame = clip->get(result.stats.frame);
                return true;
            }
            ReadFrame next;
            if (!read_ahead->next(next)) return false;
            sayNotes(next.notes);
            frame = std::move(next.frame);
            result = synthesizer->process(frame);
            return true;
        } catch (const InputError& e) {
            if (e.subject == InputError::Subject::Target && parser.has("--size"))
                throw UsageError("--size " + parser.text("--size") + ": " + e.what());
            const std::string example = keyed ? "the keyframes" : style.a_path;
            throw std::runtime_error((e.subject == InputError::Subject::Target ? input : example) + ": " + e.what());
        }
    };
    // An error here comes after the writes of the frames before it: where one of those fails, that is the error.
    std::exception_ptr synthesis_error;
    try {
        for (;;) {
            MadeFrame made;  // a new one each frame: the writer still holds the last one's images
            if (frames_made >= max_frames || interrupted() || !synthesize(made.input, made.result)) break;
            ++frames_made;
            if (!write_behind.push(std::move(made))) break;  // a write failed: finish() says how
            sayWritten();
        }
    } catch (...) {
        synthesis_error = std::current_exception();
    }
    if (read_ahead) read_ahead->stop();
    std::string disk_full, broken_pipe;
    bool stream_stopped = false;
    try {
        write_behind.finish();
    } catch (const DiskFullError& e) {
        disk_full = e.what();
    } catch (const BrokenPipeError& e) {
        broken_pipe = e.what();
    } catch (const StreamStopped& e) {
        std::fprintf(stderr, "\n%s\n", printable(e.what()).c_str());
        stream_stopped = true;  // interrupted(): the run ends as any interrupted run does
    }
    sayWritten();
    if (synthesis_error && disk_full.empty() && broken_pipe.empty() && !stream_stopped)
        std::rethrow_exception(synthesis_error);
    progress.finish(writer.framesWritten(), modeNote(last), modeFields(last));
    if (interrupted() && writer.framesWritten() == 0) {
        std::printf("%s: interrupted before the first frame: nothing written\n", printable(output).c_str());
        return kInterruptedExitCode;  // the writer's partial file goes with it
    }
    for (const std::string& note : reader.takeNotes()) std::fprintf(stderr, "%s\n", printable(note).c_str());
    // The side outputs first: where one fails, nothing is left under OUTPUT's name either. A
    // reader of -o - that went away keeps them too: they are of the frames it was given.
    const auto writeSideOutputs = [&] {
        if (stats_on_stdout)
            std::fputs(csv.c_str(), stdout);
        else if (parser.has("--stats"))
            writeTextFile(parser.text("--stats"), csv);
        if (parser.has("--contact-sheet")) writeImage(parser.text("--contact-sheet"), sheet.image());
        if (modes_writer) modes_writer->close();
    };
    if (!broken_pipe.empty()) {
        writeSideOutputs();
        std::fprintf(stderr, "%s: stopped\n", printable(broken_pipe).c_str());
        return kBrokenPipeExitCode;
    }
    // Only a count the container keeps: Matroska's estimate from its duration may be the audio's.
    const int counted = reader.file().counted_frames;
    if (disk_full.empty() && !interrupted() && writer.framesWritten() < max_frames && reader.framesRead() < counted)
        std::fprintf(stderr,
                     "%s: the stream ended after %d frames, where the container counts %d (a damaged or "
                     "cut file, or a wrong header): the output holds every frame that could be decoded\n",
                     printable(input).c_str(), reader.framesRead(), counted);
    if (!disk_full.empty()) {
        if (modes_writer) modes_writer->close();
        // No copy with audio: it would need the room of the video again.
        const bool audio_lost =
            keep_audio && sinkKind(output) == SinkKind::Container &&
            std::any_of(reader.file().others.begin(), reader.file().others.end(),
                        [](const VideoFile::Stream& s) { return s.type == AVMediaTypeCode::Audio; });
        stopOnFullOutput(writer, disk_full, audio_lost ? "the audio: no room for the copy that adds it" : "");
    }
    writeSideOutputs();
    // Not on a full disk (above): the copy with audio would need the room of the video again.
    if (keep_audio) writer.keepAudioOf(input);
    writer.close();
    for (const std::string& note : writer.takeNotes()) std::fprintf(stderr, "%s\n", printable(note).c_str());
    if (!spool_full.empty()) stopOnFullOutput(writer, spool_full);
    std::fprintf(stats_on_stdout ? stderr : stdout, "%s: %d frames %dx%d%s%s\n",
                 output == "-" ? "stdout" : printable(output).c_str(), writer.framesWritten(), output_size.width,
                 output_size.height, cut_frames.empty() ? "" : (", " + shotCutsNote(cut_frames)).c_str(),
                 interrupted() ? " (interrupted: every finished frame kept)" : "");
    noteOlderSequenceFrames(output, writer.framesWritten());
    return interrupted() ? kInterruptedExitCode : 0;
}

}  // namespace analogies::cli
