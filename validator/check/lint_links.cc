// Lint findings linked from the failing terms they may explain (check.h, link_lint_to_terms).
#include <algorithm>

#include "check/check.h"
#include "common/rule_ids.h"

namespace fiatlux::check {

void link_lint_to_terms(const spec::Spec& spec, CheckResult& result) {
  const auto expected = lint::expected_uniforms(spec);
  const auto& items = result.lint.diagnostics.items();
  for (auto& term : result.terms) {
    // A term a named mistake explains at every sample needs no other explanation.
    if (term.status != TermStatus::Fail || (term.diagnosis && term.diagnosis->explained()))
      continue;
    for (size_t i = 0; i < items.size(); ++i) {
      const auto& d = items[i];
      if (d.subject.empty() || d.severity == Severity::Note) continue;
      bool known = false, feeds = false;
      for (const auto& e : expected) {
        const bool same = e.name == d.subject || e.name.rfind(d.subject + ".", 0) == 0 ||
                          e.name.rfind(d.subject + "[", 0) == 0;
        if (!same) continue;
        known = true;
        feeds |= std::find(e.terms.begin(), e.terms.end(), term.id) != e.terms.end();
      }
      if (known ? !feeds : d.rule == rules::kUniformUnused.id) continue;
      term.lint_refs.push_back(static_cast<int>(i));
      term.notes.push_back("may be explained by " + std::string(severity_name(d.severity)) + " " +
                           d.rule + " at " + d.where.str() + ": " + d.message);
    }
  }
}

}  // namespace fiatlux::check
