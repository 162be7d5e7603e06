// A style folder: the example pair and what goes with it.
//   A.png, Ap.png   the unfiltered and the filtered example (one size)
//   style.ini       settings (style_settings.hpp); optional
//   thumb.png       a small picture of A' for galleries
//   NOTICE.md       the artwork, its artist, origin and licence, and how A was made
#pragma once
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "style/style_settings.hpp"

namespace analogies {

struct StyleFolder {
    std::string dir;   // as given, or found under the styles root
    std::string name;  // the folder's own name
    StyleSettings settings;

    std::string aPath() const { return dir + "/A.png"; }
    std::string aPrimePath() const { return dir + "/Ap.png"; }
    std::string settingsPath() const { return dir + "/style.ini"; }
    std::string thumbnailPath() const { return dir + "/thumb.png"; }
};

// True where `dir` holds an A.png and an Ap.png.
bool isStyleFolder(const std::string& dir);
// Reads the folder's settings; throws IoError naming what is missing or malformed.
StyleFolder openStyleFolder(const std::string& dir);
struct StyleListing {
    std::vector<StyleFolder> styles;    // root by root, by name within each
    std::vector<std::string> problems;  // one line per folder left out (its IoError's message)
};

// The style folders directly under each root, each read on its own so that a malformed one is
// said and left out instead of hiding the others; a root that does not exist adds nothing.
StyleListing listStyleFolders(const std::vector<std::string>& roots);

// Long side 160 px, from A'.
cv::Mat styleThumbnail(const cv::Mat& a_prime);

struct NewStyle {
    cv::Mat a, a_prime;  // BGR 8-bit, one size
    StyleSettings settings;
    std::string notice;  // NOTICE.md's text
};

// A NOTICE.md for a new style, with the blanks a maker fills in: artwork, artist, licence.
std::string noticeTemplate(const std::string& name, const std::string& source, const std::string& how_a);

// `dir` without its trailing slashes ("/" stays "/"): the name a folder is made and said under.
std::string folderName(std::string dir);

// Throws IoError unless writeStyleFolder(dir, ..., replace) may write there: a new folder, or with
// `replace` one that exists and is empty or a style folder (isStyleFolder): --force never
// replaces the files of a folder that is not a style. Call before the work.
void checkStyleFolderWritable(const std::string& dir, bool replace);
// Writes every file of a style folder at `dir`, creating it (checkStyleFolderWritable first). An existing folder is refused
// (IoError) unless `replace`, and then keeps its NOTICE.md (someone's filled-in credits). The
// files are written beside their names and renamed, so a failed write leaves the old files; a
// folder made here is removed again where a write fails.
void writeStyleFolder(const std::string& dir, const NewStyle& style, bool replace);
// Rewrites only style.ini (the gallery's "save these settings").
void saveStyleSettings(const StyleFolder& folder, const StyleSettings& settings);

}  // namespace analogies
