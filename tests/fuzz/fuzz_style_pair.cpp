// Fuzzes the style-pair loading path: the bytes as an image file read the way --a/--ap are,
// then prepared as an example pair for a small target. Only IoError and InputError may escape.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <unistd.h>

#include "engine/style_model.hpp"
#include "io/image_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static const std::string path = "/tmp/analogies-fuzz-" + std::to_string(getpid()) + ".png";
    if (FILE* f = std::fopen(path.c_str(), "wb")) {
        std::fwrite(data, 1, size, f);
        std::fclose(f);
    }
    try {
        const cv::Mat image = analogies::readImage(path);
        if (image.total() > 1 << 20) return 0;  // large decodes are slow, not interesting
        analogies::AnalogyParams params;
        params.levels = 2;
        analogies::StyleModel model(image, image, {32, 32}, params);
        model.indexAllLevels();
        if (model.levels() != 2) __builtin_trap();
    } catch (const analogies::IoError&) {
    } catch (const analogies::InputError&) {
    }
    return 0;
}
