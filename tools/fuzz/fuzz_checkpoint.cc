// parse_checkpoint on arbitrary text (OUT/checkpoint.json, which `d2k synth --resume` reads);
// an accepted checkpoint must be written back by checkpoint_text as a fixed point.
#include "d2k/synth/checkpoint.h"
#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text = d2k::fuzz::text_of(data, size);
  d2k::fuzz::accept_input_errors([&] {
    const d2k::Checkpoint c = d2k::parse_checkpoint(text, "checkpoint.json");
    const std::string written = d2k::checkpoint_text(c);
    std::string again;
    try {
      again = d2k::checkpoint_text(d2k::parse_checkpoint(written, "written.json"));
    } catch (const d2k::InputError& e) {
      std::fprintf(stderr, "written checkpoint does not parse: %s\n%s\n", e.what(), written.c_str());
      std::abort();
    }
    d2k::fuzz::check(again == written, "checkpoint_text of a parsed checkpoint is a fixed point");
  });
  return 0;
}
