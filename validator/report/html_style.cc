// The HTML report's stylesheet: one page, no network, light and dark schemes.
#include "report/html_report.h"

namespace fiatlux::report {

const char* html_css() {
  return R"css(
:root{--bg:#f4f6f9;--card:#fff;--ink:#1d2430;--muted:#5b6573;--line:#dfe4ea;--pass:#15803d;
--pass-bg:#e7f6ec;--fail:#c62828;--fail-bg:#fdecec;--skip:#6b7280;--skip-bg:#eef0f3;
--accent:#2563eb;
--code:#f1f3f7}
*{box-sizing:border-box}
body{margin:0;background:var(--bg);color:var(--ink);
font:15px/1.5 system-ui,-apple-system,"Segoe UI",Roboto,"Helvetica Neue",Arial,sans-serif}
main{max-width:1120px;margin:0 auto;padding:24px 20px 48px}
h1{font-size:26px;margin:0 0 4px;line-height:1.2}
h2{font-size:19px;margin:0 0 12px}
h3{font-size:16px;margin:0 0 6px;display:flex;align-items:center;gap:8px}
code,pre{font-family:ui-monospace,SFMono-Regular,Menlo,Consolas,monospace;font-size:13px}
code{background:var(--code);padding:1px 5px;border-radius:4px}
a{color:var(--accent);text-decoration:none}
a:hover{text-decoration:underline}
section,header.hero{background:var(--card);border:1px solid var(--line);border-radius:12px;
padding:18px 20px;margin:0 0 18px;box-shadow:0 1px 2px rgba(16,24,40,.04)}
header.hero{display:flex;gap:20px;align-items:center;border-left:8px solid var(--pass)}
header.hero.fail,header.hero.error{border-left-color:var(--fail)}
.badge{font-weight:800;font-size:22px;letter-spacing:.06em;padding:14px 18px;border-radius:10px;
background:var(--pass-bg);color:var(--pass);min-width:96px;text-align:center}
.fail .badge,.error .badge{background:var(--fail-bg);color:var(--fail)}
.hero p{margin:2px 0;color:var(--muted)}
.hero .score{font-size:17px;color:var(--ink);font-weight:600}
.meter{height:8px;background:var(--line);border-radius:4px;overflow:hidden;max-width:360px;
margin:6px 0}
.meter>span{display:block;height:100%;background:var(--pass)}
.fail .meter>span{background:linear-gradient(90deg,var(--pass),#65a30d)}
.chip{display:inline-block;background:var(--fail-bg);color:var(--fail);border-radius:999px;
padding:1px 10px;margin:2px 4px 2px 0;font:600 13px ui-monospace,Menlo,Consolas,monospace}
.lede{color:var(--muted);margin:-4px 0 12px}
table.terms{width:100%;border-collapse:collapse}
table.terms th{text-align:left;font-size:12px;text-transform:uppercase;letter-spacing:.05em;
color:var(--muted);border-bottom:2px solid var(--line);padding:6px 8px}
table.terms td{border-bottom:1px solid var(--line);padding:8px;vertical-align:top}
table.terms tr.fail td{background:#fffafa}
table.terms .what,.explain{color:var(--muted);font-size:13px}
.num{font-variant-numeric:tabular-nums;white-space:nowrap}
.status{display:inline-block;font-weight:700;font-size:12px;text-transform:uppercase;
border-radius:6px;padding:2px 8px}
.status.pass{background:var(--pass-bg);color:var(--pass)}
.status.fail{background:var(--fail-bg);color:var(--fail)}
.status.skipped{background:var(--skip-bg);color:var(--skip)}
.renders{display:grid;grid-template-columns:repeat(auto-fit,minmax(300px,1fr));gap:14px}
figure{margin:0}
.renders img{width:100%;height:auto;border-radius:8px;display:block;background:#20242c}
figcaption{font-size:13px;color:var(--muted);margin-top:6px}
figcaption b{color:var(--ink)}
.legend-bar{width:100%;max-width:340px;height:auto;display:block;margin-top:6px}
.legend-bar text{font:10px system-ui,sans-serif;fill:#5b6573}
article.term-plots{border-top:1px solid var(--line);padding:14px 0 6px}
article.term-plots:first-of-type{border-top:0;padding-top:0}
.plots{display:grid;grid-template-columns:repeat(auto-fill,minmax(330px,1fr));gap:12px}
.plots svg.plot{width:100%;height:auto;border:1px solid var(--line);border-radius:8px}
.diagnosis{background:var(--fail-bg);border-radius:8px;padding:10px 12px;margin:8px 0 12px}
.diagnosis p{margin:2px 0}
.note{color:var(--muted);font-size:13px;margin:4px 0}
.finding{border:1px solid var(--line);border-left:5px solid var(--fail);border-radius:8px;
padding:10px 12px;margin:0 0 10px}
.finding.warning{border-left-color:#d97706}
.finding.note{border-left-color:var(--accent)}
.finding .where{display:flex;gap:8px;align-items:baseline;flex-wrap:wrap}
.finding .sev{font-weight:700;text-transform:uppercase;font-size:12px;color:var(--fail)}
.finding.warning .sev{color:#b45309}
.finding.note .sev{color:var(--accent)}
.finding .rule{color:var(--muted);font-size:13px}
.finding .msg{margin:6px 0}
.finding .hint{margin:6px 0 0;color:var(--muted)}
pre.src{background:#1f2430;color:#e6e9ef;border-radius:6px;padding:8px 10px;overflow-x:auto;
margin:6px 0}
pre.src .ln{color:#7f8898;user-select:none}
pre.src .caret{color:#ff8a80;font-weight:700}
.clean{color:var(--pass);font-weight:600}
footer{color:var(--muted);font-size:12px;text-align:center;margin-top:18px}
@media (prefers-color-scheme:dark){
:root{--bg:#12151b;--card:#1b2029;--ink:#e6e9ef;--muted:#9aa3b2;--line:#2c3340;--pass:#4ade80;
--pass-bg:#153323;--fail:#f87171;--fail-bg:#3a1d1f;--skip:#9ca3af;--skip-bg:#262b34;
--accent:#60a5fa;--code:#262c37}
table.terms tr.fail td{background:#211a1c}
svg.plot{filter:none}
}
)css";
}

}  // namespace fiatlux::report
