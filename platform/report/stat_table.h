// A report's counts as one table of (JSON key, member): the JSON block is
// written from it, and where the summary prints the same list (a count and
// its word, as "5 partition, 3 leaf"), the summary too, so the two cannot
// drift apart (issue 14).
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <ostream>

namespace bvh::report {

template <class Report>
struct Count {
    const char* key;  // the JSON key
    uint64_t Report::*member;
    const char* word = "";  // the summary's word after the number, for a list the summary prints
};

// Writes the counts into an object, beside its other keys.
template <class Report, std::size_t N>
void add_counts(nlohmann::json& j, const Report& r, const Count<Report> (&table)[N]) {
    for (const auto& c : table) j[c.key] = r.*c.member;
}

template <class Report, std::size_t N>
nlohmann::json counts_json(const Report& r, const Count<Report> (&table)[N]) {
    nlohmann::json j = nlohmann::json::object();
    add_counts(j, r, table);
    return j;
}

// "5 partition, 3 leaf, ...": the summary's list, in the table's order.
template <class Report, std::size_t N>
std::ostream& print_counts(std::ostream& out, const Report& r, const Count<Report> (&table)[N]) {
    for (std::size_t i = 0; i < N; ++i) out << (i ? ", " : "") << r.*table[i].member << " " << table[i].word;
    return out;
}

// A figure of any JSON type (a count, a ratio, a name, or one computed from
// several members): its key and how to read it. A block whose figures are not
// all counts is written from a table of these, in the table's order (the JSON
// object itself orders its keys).
template <class Report>
struct Stat {
    const char* key;
    nlohmann::json (*get)(const Report&);
};

template <class MemberPointer>
struct MemberOf;
template <class Class, class Type>
struct MemberOf<Type Class::*> {
    using type = Class;
};

// The getter of a plain member, for a Stat table: {"nodes", member<&TreeMetrics::nodes>}.
template <auto Member>
nlohmann::json member(const typename MemberOf<decltype(Member)>::type& r) {
    return r.*Member;
}

template <class Report, std::size_t N>
void add_stats(nlohmann::json& j, const Report& r, const Stat<Report> (&table)[N]) {
    for (const auto& s : table) j[s.key] = s.get(r);
}

template <class Report, std::size_t N>
nlohmann::json stats_json(const Report& r, const Stat<Report> (&table)[N]) {
    nlohmann::json j = nlohmann::json::object();
    add_stats(j, r, table);
    return j;
}

}  // namespace bvh::report
