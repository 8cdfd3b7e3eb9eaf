// JUnit XML, as GitLab's unit-test reports and the common GitHub actions read it: <testsuites> with
// one <testsuite> holding a testcase for lint and one per term; a failing term carries <failure
// message=... type=...> with the diagnosis in its body, a skipped term <skipped/>, and a check that
// could not run an <error>. Attributes: name, tests, failures, errors, skipped, time.
#pragma once

#include <string>

#include "check/result.h"
#include "report/context.h"

namespace fiatlux::report {

std::string junit_xml(const check::CheckResult& result, const ReportContext& context);

}  // namespace fiatlux::report
