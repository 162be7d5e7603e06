# libFuzzer targets over the command-line and parameter parsing, the style-pair loading path,
# style.ini parsing and the PNG and JPEG decoders.
foreach(target fuzz_args fuzz_style_pair fuzz_style_settings fuzz_still_codecs)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE analogies_cli_options analogies_engine analogies_io analogies_style)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
