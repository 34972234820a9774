#include "report/hw_stats.h"

#include <string>
#include <string_view>

namespace bvh::report {

namespace {
// The JSON pointer of a dotted path.
nlohmann::json::json_pointer pointer(const std::string& path) {
    std::string p = "/" + path;
    for (char& c : p)
        if (c == '.') c = '/';
    return nlohmann::json::json_pointer(p);
}
}  // namespace

const std::vector<HwStat>& hw_stats() {
    static const std::vector<HwStat> stats = {
#define BVH_FIELD(type, name, init)
#define BVH_STAT(type, name, path, unit, kind, summary, word, from, description) \
    {#name,                                                                      \
     path,                                                                       \
     unit,                                                                       \
     StatKind::kind,                                                             \
     SummaryList::summary,                                                       \
     word,                                                                       \
     std::string_view(#from) != "by_hand",                                       \
     description,                                                                \
     [](const hw::HwReport& r) -> nlohmann::json { return r.name; }},
#include "results/hw_report_stats.def"
#undef BVH_FIELD
#undef BVH_STAT
    };
    return stats;
}

const char* to_string(StatKind k) {
    switch (k) {
        case StatKind::counter: return "counter";
        case StatKind::ratio: return "ratio";
        case StatKind::figure: return "figure";
        case StatKind::list: return "list";
    }
    return "?";
}

void add_stats_json(nlohmann::json& level, const hw::HwReport& r) {
    for (const HwStat& s : hw_stats())
        if (*s.path) level[pointer(s.path)] = s.get(r);
}

std::ostream& print_summary_list(std::ostream& out, const hw::HwReport& r, SummaryList list) {
    bool first = true;
    for (const HwStat& s : hw_stats()) {
        if (s.summary != list) continue;
        out << (first ? "" : ", ") << s.get(r) << " " << s.word;
        first = false;
    }
    return out;
}

bool summary_list_empty(SummaryList list) {
    for (const HwStat& s : hw_stats())
        if (s.summary == list) return false;
    return true;
}

nlohmann::json hw_stats_json() {
    nlohmann::json j = nlohmann::json::object();
    for (const HwStat& s : hw_stats())
        if (*s.path)
            j[s.path] = {{"unit", s.unit},
                         {"kind", to_string(s.kind)},
                         {"description", s.description},
                         {"source", s.from_unit ? "unit" : "collect_report"}};
    return j;
}

}  // namespace bvh::report
