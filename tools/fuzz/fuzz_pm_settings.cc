// a pm p-file (the file `d2k synth PM.p` reads first) on arbitrary text: PFile::parse, then
// read_pm_settings and make_cfg_filters, as the synthesizer does before it opens any other file.
#include "d2k/io/pfile.h"
#include "d2k/synth/filters.h"
#include "d2k/synth/pm_settings.h"
#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text = d2k::fuzz::text_of(data, size);
  d2k::fuzz::accept_input_errors([&] {
    const d2k::PFile p = d2k::PFile::parse(text, "pm.p");
    const d2k::PmSettings s = d2k::read_pm_settings(p);
    d2k::make_cfg_filters(s.filters, p);
    p.unused_warnings();
  });
  return 0;
}
