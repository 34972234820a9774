// The paper's figures beside ours (report/paper_comparison.h) are those of
// ../shared/paper/paper_figures.json and the stand-in map
// platform/report/paper_standins.json, read here at run time from the files
// themselves: the figures are typed in once (issue 21, item 7).
#include "report/paper_comparison.h"
#include "report/paper_data.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <set>
#include <string>

using namespace bvh;

namespace {
nlohmann::json read_json(const std::string& path) {
    std::ifstream in(path);
    EXPECT_TRUE(in.good()) << path;
    return nlohmann::json::parse(in);
}
}  // namespace

TEST(PaperComparison, FiguresAreThoseOfTheSharedFileAndTheOneStandInMap) {
    const nlohmann::json paper = read_json(BVHSIM_PAPER_FIGURES);
    const nlohmann::json standins = read_json(BVHSIM_SOURCE_DIR "/platform/report/paper_standins.json");
    EXPECT_EQ(std::string(report::paper_figures_path()), BVHSIM_PAPER_FIGURES);
    const nlohmann::json& t1 = paper.at("table1_build").at("scenes");
    const nlohmann::json& t2 = paper.at("table2_sah_percent_of_sweep").at("ours");
    std::set<std::string> compared;
    for (const auto& s : standins.at("standins")) {
        const std::string name = s.at("paper");
        const auto f = report::paper_figures_for(s.at("scene").get<std::string>());
        if (!t1.contains(name)) {  // Table 2 only: no build to compare
            EXPECT_FALSE(f.has_value()) << name;
            continue;
        }
        ASSERT_TRUE(f.has_value()) << name;
        compared.insert(name);
        EXPECT_EQ(f->paper_scene, name + " (" + t1.at(name).at("triangles_text").get<std::string>() + ")");
        EXPECT_EQ(f->same_model, s.at("same_model").get<bool>()) << name;
        EXPECT_EQ(f->ms, t1.at(name).at("hardware_ms").get<double>()) << name;
        EXPECT_EQ(f->megabytes, t1.at(name).at("hardware_mb").get<double>()) << name;
        EXPECT_EQ(f->sah_percent, t2.at(name).get<double>()) << name;
    }
    // Every Table 1 scene has its stand-in, and nothing else is compared.
    std::set<std::string> table1;
    for (const auto& [name, row] : t1.items()) table1.insert(name);
    EXPECT_EQ(compared, table1);
    EXPECT_EQ(report::paper_figures().size(), table1.size());
    EXPECT_FALSE(report::paper_figures_for("cgal_armadillo.glb").has_value());
    EXPECT_FALSE(report::paper_figures_for("default").has_value());
}
