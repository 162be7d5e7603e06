// Keyframes on disk. `analogies keyframes` writes, for each frame N it is asked for, NNNNN.png (the
// frame exactly as `video` sees it: the same decoder, the same working size) and NNNNN-paint.png
// (a copy to paint over). `video --keyframes FOLDER` reads the paintings back; `--keyframe N=PATH`
// names one painting of frame N.
#pragma once
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "cli/args.hpp"
#include "engine/keyframes.hpp"
#include "io/keyframe_names.hpp"

namespace analogies::cli {

struct KeyframePainting {
    int frame = 0;
    std::string path;
    bool from_folder = false;  // found in --keyframes' folder (which may hold copies not painted yet)
};

// --keyframe and --keyframes, taken by `video`.
void addKeyframeOptions(ArgParser& parser);
bool hasKeyframes(const ArgParser& parser);
// Every painting --keyframes' folder holds and every --keyframe N=PATH, sorted by frame. Throws
// UsageError for a malformed N=PATH or two paintings of one frame, IoError for a folder that holds
// no painting.
std::vector<KeyframePainting> keyframePaintings(const ArgParser& parser);

// The paintings read, each of `size` (IoError naming the painting where it is not, or where it
// does not decode).
std::vector<Keyframe> readPaintings(const std::vector<KeyframePainting>& paintings, cv::Size size);
// Checks the keyframes against the clip that `frames` holds, frame_count frames of it: UsageError
// for one past its end; a copy from the folder that is still its frame is left out and said, and
// IoError where none is left.
void checkKeyframes(std::vector<Keyframe>& keyframes, const std::vector<KeyframePainting>& paintings,
                    FrameStore& frames, int frame_count, const std::string& clip);

}  // namespace analogies::cli
