// Fuzzes the command line: NUL-separated tokens through the parser of `analogies video` and the
// readers of every shared option. Anything but a UsageError escaping is a bug.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "cli/args.hpp"
#include "cli/options.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    std::vector<std::string> tokens(1);
    for (size_t i = 0; i < size && tokens.size() < 64; ++i) {
        if (data[i] == 0) tokens.emplace_back();
        else tokens.back() += static_cast<char>(data[i]);
    }
    using namespace analogies::cli;
    ArgParser parser("fuzz", "fuzz");
    addStyleOptions(parser);
    parser.option("-i", "IN", "").option("-o", "OUT", "").option("--size", "WxH", "").option("--frames", "N", "");
    addTemporalOptions(parser);
    try {
        if (!parser.parse(tokens)) return 0;
        const analogies::TemporalParams params = readTemporalParams(parser);
        const cv::Size size = readSize(parser, "--size", {320, 240});
        parser.integer("--frames", 1, 1, 1 << 30);
        if (params.coherence.eps1 > params.coherence.eps2 || params.coherence.n % 2 == 0 || size.width < 8) __builtin_trap();
    } catch (const analogies::UsageError&) {
    }
    return 0;
}
