#include "support/media_probe.hpp"

#include <algorithm>
#include <cstdlib>
#include <cmath>
#include <gtest/gtest.h>
#include <map>
#include <regex>
#include <sstream>

#include "support/cli_runner.hpp"

namespace analogies::test {
namespace {

// ffprobe's compact lines: `section|key=value|key=value`.
std::map<std::string, std::string> fields(const std::string& line) {
    std::map<std::string, std::string> found;
    std::istringstream parts(line);
    std::string part;
    while (std::getline(parts, part, '|')) {
        const size_t equals = part.find('=');
        if (equals != std::string::npos) found[part.substr(0, equals)] = part.substr(equals + 1);
    }
    return found;
}

double seconds(const std::string& text) { return text.empty() || text == "N/A" ? 0.0 : std::atof(text.c_str()); }

}  // namespace

std::vector<ProbedStream> probeStreams(const std::string& path) {
    const Outcome probe = runShell("(ffprobe -v error -show_entries stream=index,codec_type,codec_name:"
                                   "packet=stream_index,pts_time,duration_time -of compact '" + path + "' 2>/dev/null)");
    std::vector<ProbedStream> streams;
    std::map<size_t, std::vector<std::pair<double, double>>> packets;  // start, duration
    std::istringstream lines(probe.output);
    std::string line;
    while (std::getline(lines, line)) {
        const std::map<std::string, std::string> f = fields(line);
        if (line.rfind("packet|", 0) == 0 && f.count("stream_index") && f.count("pts_time") && f.at("pts_time") != "N/A") {
            packets[std::stoul(f.at("stream_index"))].emplace_back(seconds(f.at("pts_time")), seconds(f.at("duration_time")));
        } else if (line.rfind("stream|", 0) == 0 && f.count("index")) {
            const size_t index = std::stoul(f.at("index"));
            streams.resize(std::max(streams.size(), index + 1));
            streams[index].type = f.count("codec_type") ? f.at("codec_type") : "";
            streams[index].codec = f.count("codec_name") ? f.at("codec_name") : "";
        }
    }
    // An encoder's priming (AAC's 1024 samples) is in packets before the start; decoders drop it.
    const Outcome frames = runShell("(ffprobe -v error -select_streams a -show_entries frame=stream_index,pts_time "
                                    "-of compact '" + path + "' 2>/dev/null)");
    std::map<size_t, double> first_frame_s;
    std::istringstream frame_lines(frames.output);
    while (std::getline(frame_lines, line)) {
        const std::map<std::string, std::string> f = fields(line);
        if (f.count("stream_index") && f.count("pts_time") && f.at("pts_time") != "N/A")
            first_frame_s.emplace(std::stoul(f.at("stream_index")), seconds(f.at("pts_time")));
    }
    for (auto& [index, times] : packets) {
        if (index >= streams.size() || times.empty()) continue;
        ProbedStream& s = streams[index];
        double last_s = times.front().first;
        s.start_s = last_s;
        for (const auto& [start, duration] : times) {
            s.start_s = std::min(s.start_s, start);
            last_s = std::max(last_s, start);
        }
        if (s.type == "video" && times.size() > 1) s.frame_s = (last_s - s.start_s) / static_cast<double>(times.size() - 1);
        s.end_s = s.start_s;
        if (first_frame_s.count(index)) s.start_s = first_frame_s.at(index);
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
        EXPECT_TRUE(std::regex_match(audio[i].codec, std::regex(codecs[i]))) << audio[i].codec;
        EXPECT_NEAR(audio[i].start_s - video[0].start_s, audio_start_s, video[0].frame_s);
        EXPECT_NEAR(audio[i].end_s, video[0].end_s, tolerance_s.value_or(video[0].frame_s));
    }
    return audio.empty() ? 0.0 : audio[0].end_s;
}

}  // namespace analogies::test
