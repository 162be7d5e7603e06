// Fuzzes style.ini parsing: any bytes are settings or one IoError naming the file and line, and
// settings that parse format back into a file that parses to the same values.
#include <cstddef>
#include <cstdint>
#include <string>

#include "io/image_io.hpp"
#include "style/style_settings.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const analogies::StyleSettings parsed = analogies::parseStyleSettings(text, "style.ini");
        if (parsed.description.find('\n') != std::string::npos) return 0;  // one line per key by construction
        const std::string again = analogies::formatStyleSettings(parsed);
        if (analogies::formatStyleSettings(analogies::parseStyleSettings(again, "style.ini")) != again) __builtin_trap();
    } catch (const analogies::IoError& e) {
        if (std::string(e.what()).rfind("style.ini", 0) != 0) __builtin_trap();
    }
    return 0;
}
