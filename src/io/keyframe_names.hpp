// The names of a keyframe folder's files, one rule for `analogies keyframes`, `video --keyframes`
// and the live window: NNNNN.png, frame NNNNN as the synthesis sees it, and NNNNN-paint.png, its
// copy to paint over (saved back as any image format a paint program writes).
#pragma once
#include <string>

namespace analogies {

std::string keyframeFramePath(const std::string& folder, int frame);
std::string keyframePaintingPath(const std::string& folder, int frame);
// The frame a file of this name paints (NNNNN-paint.png, .jpg, ...), or -1.
int paintingFrame(const std::string& name);
// The frame a file of this name is or paints, as keyframeFramePath or paintingFrame names it, or -1.
int keyframeFileFrame(const std::string& name);

}  // namespace analogies
