// PFile::parse on arbitrary text, then the whole-file queries and typed lookups every reader
// relies on (with and without overrides), for a few short names the fuzzer can spell.
#include "d2k/io/pfile.h"
#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text = d2k::fuzz::text_of(data, size);
  d2k::fuzz::accept_input_errors([&] {
    d2k::PFile p = d2k::PFile::parse(text, "fuzz.p");
    const std::vector<std::string> contexts = p.contexts();
    for (const std::string& ctx : contexts) {
      for (const char* name : {"a", "b", "label", "aX", "aR"}) {
        d2k::fuzz::accept_input_errors([&] { p.get_int(ctx, name, 0); });
        d2k::fuzz::accept_input_errors([&] { p.get_double(ctx, name, 0.0); });
        d2k::fuzz::accept_input_errors([&] { p.get_string(ctx, name, ""); });
        d2k::fuzz::accept_input_errors([&] { p.get_enum(ctx, name, {"x", "y"}, "x"); });
        d2k::fuzz::accept_input_errors([&] { p.get_flag(ctx, name, false); });
        p.value_location(ctx, name);
      }
      d2k::fuzz::accept_input_errors([&] { p.get_vector(ctx, "a", Eigen::Vector3d::Zero()); });
      d2k::fuzz::accept_input_errors([&] { p.get_quaternion(ctx, "a", Eigen::Quaterniond::Identity()); });
    }
    // an override of every other context's `b`, then the same lookups see it
    for (size_t i = 0; i < contexts.size(); i += 2) p.set_override(contexts[i], "b", 2.5);
    for (const std::string& ctx : contexts) {
      d2k::fuzz::accept_input_errors([&] { p.get_int(ctx, "b"); });
      d2k::fuzz::accept_input_errors([&] { p.get_double(ctx, "b"); });
    }
    p.unused_warnings();
  });
  return 0;
}
