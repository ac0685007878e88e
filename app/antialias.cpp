#include "app/antialias.hpp"

#include "core/sample_pattern.hpp"

namespace sightline::app {

AntiAliasing parse_aa_method(const std::string& text) {
  AntiAliasing aa;
  if (text == "exact")
    aa.exact = true;
  else
    aa.sampling = parse_sampling(text, "--aa");
  return aa;
}

std::string aa_method_name(const AntiAliasing& aa) { return aa.exact ? "exact" : sampling_name(aa.sampling); }

bool is_antialiased(const AntiAliasing& aa) {
  return aa.exact || aa.sampling.pattern != SamplePattern::Center || aa.filter.kind != FilterKind::Box;
}

}  // namespace sightline::app
