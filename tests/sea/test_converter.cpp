// binnacle_wmm_convert: the shipped data/wmm files are what the converter makes of the JSON, and the
// .cof read back holds exactly the JSON's coefficients in GeographicLib's layout.
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_harness.hpp"

namespace {

namespace fs = std::filesystem;
using binnacle::clitest::run_process;
using binnacle::clitest::slurp;

nlohmann::json source_json() {
    std::ifstream in(BINNACLE_WMM_JSON);
    return nlohmann::json::parse(in);
}

struct CoefficientSet {
    std::int32_t N = -1, M = -1;
    std::vector<double> C, S;
};

/// Reads the .cof as GeographicLib does: 8-byte id, then two sets (N, M, C, S).
std::vector<CoefficientSet> read_cof(const std::string& bytes, std::string& id) {
    std::size_t pos = 0;
    auto take = [&](void* dst, std::size_t n) {
        if (pos + n > bytes.size()) throw std::runtime_error("short .cof");
        std::memcpy(dst, bytes.data() + pos, n);
        pos += n;
    };
    char idbuf[8];
    take(idbuf, 8);
    id.assign(idbuf, 8);
    std::vector<CoefficientSet> sets;
    for (int k = 0; k < 2; ++k) {
        CoefficientSet s;
        take(&s.N, 4);
        take(&s.M, 4);
        const std::size_t csize = static_cast<std::size_t>((s.M + 1) * (2 * s.N - s.M + 2) / 2);
        const std::size_t ssize = csize - static_cast<std::size_t>(s.N + 1);
        s.C.resize(csize);
        s.S.resize(ssize);
        take(s.C.data(), csize * 8);
        take(s.S.data(), ssize * 8);
        sets.push_back(std::move(s));
    }
    if (pos != bytes.size()) throw std::runtime_error("extra data in .cof");
    return sets;
}

void expect_set(const CoefficientSet& s, const nlohmann::json& g, const nlohmann::json& h) {
    ASSERT_EQ(s.N, 12);
    ASSERT_EQ(s.M, 12);
    // Column-major: m = 0..M, n = m..N; the sine terms start at m = 1.
    std::size_t c = 0, k = 0;
    for (int m = 0; m <= 12; ++m)
        for (int n = m; n <= 12; ++n) {
            const std::size_t i = static_cast<std::size_t>(n * (n + 1) / 2 + m);
            EXPECT_EQ(s.C[c++], g[i].get<double>()) << "g(" << n << "," << m << ")";
            if (m > 0) {
                EXPECT_EQ(s.S[k++], h[i].get<double>()) << "h(" << n << "," << m << ")";
            }
        }
    EXPECT_EQ(c, s.C.size());
    EXPECT_EQ(k, s.S.size());
}

TEST(WmmConvert, CofHoldsTheJsonCoefficients) {
    const nlohmann::json j = source_json();
    std::string id;
    const auto sets = read_cof(slurp(fs::path(BINNACLE_WMM_DATA_DIR) / "wmm2025.wmm.cof"), id);
    EXPECT_EQ(id, "WMM2025A");
    expect_set(sets[0], j["main_field_coeff_g"], j["main_field_coeff_h"]);
    expect_set(sets[1], j["secular_var_coeff_g"], j["secular_var_coeff_h"]);
    // Spot values straight from NOAA's WMM.COF (line "1 0 -29351.8 0.0 12.0 0.0" and "1 1 ...").
    EXPECT_EQ(sets[0].C[1], -29351.8);  // g(1,0)
    EXPECT_EQ(sets[1].C[1], 12.0);      // dg(1,0)
    EXPECT_EQ(sets[0].C[13], -1410.8);  // g(1,1): first of the m = 1 column
    EXPECT_EQ(sets[0].S[0], 4545.4);    // h(1,1)
    EXPECT_EQ(sets[1].S[0], -21.5);     // dh(1,1)
}

TEST(WmmConvert, RegeneratesTheShippedFilesByteForByte) {
    const fs::path out = fs::temp_directory_path() / ("binnacle_wmm_convert_test_" + std::to_string(::getpid()));
    fs::remove_all(out);
    const auto r = run_process({BINNACLE_WMM_CONVERT_EXE, BINNACLE_WMM_JSON, out.string()}, fs::temp_directory_path(),
                               std::nullopt);
    ASSERT_TRUE(r.exited) << r.describe();
    ASSERT_EQ(r.exit_code, 0) << r.describe();
    for (const char* f : {"wmm2025.wmm", "wmm2025.wmm.cof"}) {
        const std::string made = slurp(out / f), shipped = slurp(fs::path(BINNACLE_WMM_DATA_DIR) / f);
        EXPECT_FALSE(made.empty()) << f;
        EXPECT_TRUE(made == shipped) << f << " differs from the shipped data/wmm copy: rerun the converter";
    }
    fs::remove_all(out);
}

TEST(WmmConvert, RefusesBadInput) {
    const fs::path dir = fs::temp_directory_path() / ("binnacle_wmm_convert_bad_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    {
        nlohmann::json j = source_json();
        j["main_field_coeff_g"].erase(j["main_field_coeff_g"].begin());
        std::ofstream(dir / "short.json") << j.dump();
    }
    std::ofstream(dir / "garbage.json") << "{not json";
    for (const char* f : {"short.json", "garbage.json", "missing.json"}) {
        const auto r = run_process({BINNACLE_WMM_CONVERT_EXE, (dir / f).string(), (dir / "out").string()}, dir,
                                   std::nullopt);
        EXPECT_TRUE(r.exited && r.exit_code == 1) << r.describe();
        EXPECT_FALSE(fs::exists(dir / "out" / "wmm2025.wmm.cof")) << f;
    }
    const auto usage = run_process({BINNACLE_WMM_CONVERT_EXE}, dir, std::nullopt);
    EXPECT_TRUE(usage.exited && usage.exit_code == 2) << usage.describe();
    fs::remove_all(dir);
}

}  // namespace
