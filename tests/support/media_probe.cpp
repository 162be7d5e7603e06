#include "support/media_probe.hpp"

#include <algorithm>
#include <cstdlib>
#include <gtest/gtest.h>
#include <map>
#include <sstream>

#include "support/cli_runner.hpp"

namespace analogies::test {
namespace {

using Fields = std::map<std::string, std::string>;

// ffprobe's compact lines (`section|key=value|key=value`) for `entries`, a line each.
std::vector<Fields> ffprobe(const std::string& path, const std::string& entries) {
    const Outcome probe = runShell("(ffprobe -v error " + entries + " -of compact '" + path + "' 2>/dev/null)");
    std::vector<Fields> found;
    std::istringstream lines(probe.output);
    std::string line, part;
    while (std::getline(lines, line)) {
        Fields& fields = found.emplace_back();
        std::istringstream parts(line);
        while (std::getline(parts, part, '|')) {
            const size_t equals = part.find('=');
            if (equals != std::string::npos) fields[part.substr(0, equals)] = part.substr(equals + 1);
        }
    }
    return found;
}

bool timed(const Fields& f) { return f.count("pts_time") && f.at("pts_time") != "N/A"; }

// `name` is one of the names in `alternatives` ("mp2|mp3").
bool oneOf(const std::string& name, const std::string& alternatives) {
    std::istringstream parts(alternatives);
    std::string part;
    while (std::getline(parts, part, '|'))
        if (part == name) return true;
    return false;
}

double seconds(const std::string& text) { return text.empty() || text == "N/A" ? 0.0 : std::atof(text.c_str()); }

}  // namespace

std::vector<ProbedStream> probeStreams(const std::string& path) {
    std::vector<ProbedStream> streams;
    std::map<size_t, std::vector<std::pair<double, double>>> packets;  // start, duration
    for (const Fields& f : ffprobe(path,
                                   "-show_entries stream=index,codec_type,codec_name:"
                                   "packet=stream_index,pts_time,duration_time")) {
        if (f.count("stream_index") && timed(f)) {
            packets[std::stoul(f.at("stream_index"))].emplace_back(seconds(f.at("pts_time")),
                                                                   seconds(f.at("duration_time")));
        } else if (f.count("index")) {
            const size_t index = std::stoul(f.at("index"));
            streams.resize(std::max(streams.size(), index + 1));
            streams[index].type = f.count("codec_type") ? f.at("codec_type") : "";
            streams[index].codec = f.count("codec_name") ? f.at("codec_name") : "";
        }
    }
    // An encoder's priming (AAC's 1024 samples) is in packets before the start; decoders drop it.
    std::map<size_t, double> first_frame_s;
    for (const Fields& f : ffprobe(path, "-select_streams a -show_entries frame=stream_index,pts_time"))
        if (f.count("stream_index") && timed(f))
            first_frame_s.emplace(std::stoul(f.at("stream_index")), seconds(f.at("pts_time")));
    for (auto& [index, times] : packets) {
        if (index >= streams.size()) continue;
        ProbedStream& s = streams[index];
        double first_s = times.front().first, last_s = first_s;
        for (const auto& [start, duration] : times) {
            first_s = std::min(first_s, start);
            last_s = std::max(last_s, start);
        }
        if (s.type == "video" && times.size() > 1)
            s.frame_s = (last_s - first_s) / static_cast<double>(times.size() - 1);
        s.start_s = first_frame_s.count(index) ? first_frame_s.at(index) : first_s;
        s.end_s = first_s;
        for (const auto& [start, duration] : times)
            s.end_s = std::max(s.end_s, start + (s.type == "video" && duration == 0.0 ? s.frame_s : duration));
    }
    return streams;
}

std::vector<ProbedStream> streamsOf(const std::vector<ProbedStream>& streams, const std::string& type) {
    std::vector<ProbedStream> found;
    for (const ProbedStream& s : streams)
        if (s.type == type) found.push_back(s);
    return found;
}

double expectAudioInSync(const std::string& file, const std::vector<std::string>& codecs, double audio_start_s,
                         std::optional<double> tolerance_s) {
    const std::vector<ProbedStream> streams = probeStreams(file);
    const std::vector<ProbedStream> video = streamsOf(streams, "video"), audio = streamsOf(streams, "audio");
    EXPECT_EQ(video.size(), 1u) << file;
    EXPECT_EQ(audio.size(), codecs.size()) << file;
    if (video.size() != 1 || audio.size() != codecs.size()) return 0.0;
    for (size_t i = 0; i < audio.size(); ++i) {
        SCOPED_TRACE(file + ", audio stream " + std::to_string(i));
        EXPECT_TRUE(oneOf(audio[i].codec, codecs[i])) << audio[i].codec << " is not " << codecs[i];
        EXPECT_NEAR(audio[i].start_s - video[0].start_s, audio_start_s, video[0].frame_s);
        EXPECT_NEAR(audio[i].end_s, video[0].end_s, tolerance_s.value_or(video[0].frame_s));
    }
    return audio.empty() ? 0.0 : audio[0].end_s;
}

}  // namespace analogies::test
