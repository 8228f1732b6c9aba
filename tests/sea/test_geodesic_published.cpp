// Published geodesic test data for WGS84, run through Binnacle's wrappers geodesic_inverse and
// geodesic_direct (GeographicLib::Geodesic::WGS84()). Every expected number below is copied verbatim
// from a published source; nothing is recomputed with the code under test.
//
// Sources (WGS84: a = 6378137 m, f = 1/298.257223563):
//  [A] 30 lines of Karney's GeodTest data set (format "lat1 lon1 azi1 lat2 lon2 azi2 s12 a12 m12 S12",
//      lon1 = 0 always). Copied verbatim from georust/geographiclib-rs, test_fixtures/GeodTest-100.dat
//      (commit a016e8437768d15d0c207b5d9fe14258374532a6), a 100-line random sample of GeodTest-short.dat,
//      which Karney publishes at https://sourceforge.net/projects/geographiclib/files/testdata/ and
//      describes at https://geographiclib.sourceforge.io/C++/doc/geodesic.html#testgeod (computed with
//      GeodesicExact in high precision: lat1, azi1, s12 exact; lat2, lon2, azi2 to 1e-18°, m12 to 0.1 pm).
//      The 30 were chosen to cover random, short (29 m … 1.1 km), equatorial, meridional, near-pole,
//      over-the-pole and nearly antipodal (conjugate) geodesics.
//  [B] The 20 cases of GeographicLib's own regression test, geographiclib/geographiclib
//      tests/geodtest.cpp (commit 7869f55289b1db104777468554c4ca539f3092f3), fields
//      "lat1 lon1 azi1 lat2 lon2 azi2 s12 a12 m12 M12 M21 S12" (lon2 unrolled, azimuths in (−180, 180]).
//  [C] C. F. F. Karney, "Algorithms for geodesics", J. Geodesy 87, 43–55 (2013), the worked examples:
//      Table 2 (direct), Table 3 (inverse, short line), Tables 4–6 (inverse, nearly antipodal).
//  [D] The EXAMPLES section of GeographicLib's GeodSolve(1) manual page (man/GeodSolve.pod): the route
//      JFK → Singapore Changi, azimuths and waypoints to 0.1", distance to 1 m.
//
// Tolerances. GeographicLib's series solution is accurate to about 15 nm for WGS84 (GeodSolve(1),
// ACCURACY), so distances and positions are checked to 1 µm and azimuths to 1e-8° (~1 mm across
// 6000 km). Two refinements follow Karney's own accuracy test (tests/GeodTest.cpp, err[1] and err[4]):
//  * Inverse azimuths between nearly conjugate points (|m12| < 1 m: nearly antipodal) are determined
//    only to first order by the end points; there the error is measured as the displacement it causes,
//    |Δazi|·|m12| ≤ 1 µm, and for lat1 = −lat2 the swapped pair (azi2, azi1) is an equally short
//    geodesic (GeodSolve(1), MULTIPLE SOLUTIONS) and is accepted too.
//  * A direct-problem azimuth at a point very near a pole depends on the meridian there: a longitude
//    error Δλ turns north by Δλ·sin φ, so the frame-independent error Δazi − Δλ·sin φ is checked.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "binnacle/sea/bearing.hpp"
#include "reference_formulas.hpp"

namespace {

using binnacle::testing::kDeg;
using binnacle::testing::angdiff;

using binnacle::GeoPosition;

constexpr double kDistTol = 1e-6;   // m
constexpr double kAziTol = 1e-8;    // degrees
constexpr double kMeanRadius = 6371008.8;  // m, only to turn small angles into distances


std::vector<std::vector<double>> rows(const std::string& text, std::size_t fields) {
    std::vector<std::vector<double>> out;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
        if (line.find_first_not_of(" \t") == std::string::npos) continue;
        std::istringstream ls(line);
        std::vector<double> v;
        double x = 0;
        while (ls >> x) v.push_back(x);
        if (v.size() != fields) ADD_FAILURE() << "bad test line: " << line;
        else out.push_back(v);
    }
    return out;
}

// [A] GeodTest lines: lat1 lon1 azi1 lat2 lon2 azi2 s12 a12 m12 S12.
const char* const kGeodTest = R"(
.003311913742 0 90.001862369144 .001762385472585824 32.846794581272844 90.003358355630087731 3656488.4472191 32.957294150507910671 3458160.8183571795545 1055056257.496928
20.423135394589 0 169.895260694771 -21.179388017798691648 179.757116934570412271 10.155770628519677379 19917969.3423672 179.233700164312609141 141945.8619235957633 -113108441562692.361818
35.602540598169 0 111.870427868602 -19.406200172031696834 78.995799629955596127 126.810557548058637274 10299779.6328425 92.803714519858639493 6352380.0559844604728 10548034235226.819008
26.010745808687 0 .001066006762 64.958396828764391273 .001576658648546905 .002258602266785352 4328675.605565 38.949539053820959558 4003980.5302367959495 843422896.549356
23.225828498891 0 90 -23.225828498891 179.44518683104154539 90 19975528.4919571414229 179.999999999999999999 .0000000000001 0
17.162079946072 0 90 -17.162079946072 179.423239711929197618 90 19973237.8142662576352 180 0 0
72.071239718919 0 89.964343072223 -72.07123971890502904 179.813796146422114323 90.035656997118252682 20000731.2068002 179.999999977489463695 .0049842491677 50499012996.149326
89.991989548145 0 90.383140967854 -61.038150741515986969 89.631261715462284382 179.983444547483440057 16771704.5214092 150.956500662819171684 3096416.4514950950967 63475035640969.230541
18.725775553796 0 98.927919777265 18.724785210853172866 .006615636046166963 98.930043600815390181 706.2676803 .006363657651583688 706.2676788489356 1498532658.831092
89.996344967961 0 118.710939348963 -89.996002848213014514 114.609255826886658305 126.679770857297993955 20003468.6532733 179.995842549736057165 462.8051596696701 5645315274489.31877
11.748740014024 0 179.996037064439 -8.293112205271585557 .001363527637285404 179.996078816520333091 2216358.685784 19.976130176146893674 2171729.6141067742566 29450083.72759
58.439477249568 0 120.188884190371 -45.257027614034848134 86.24008736666370817 139.971022015956878884 13935207.2561946 125.493989533803135332 5182681.0212940816217 13991442864314.031129
23.287785477695 0 87.82760486416 20.452440593866921854 35.797365608165841143 101.554180235008647064 3703998.3106422 33.36907584304041324 3498331.4083548277641 9687159334175.357207
47.900780879363 0 148.758779524609 47.899309788344023215 .001327005894209747 148.759764131627358008 191.3088022 .00172115717457603 191.3088021713334 696113659.417095
2.514600234503 0 166.362139719401 2.506446532968658234 .00196695535966103 166.362225877709852834 927.7647972 .008362236444773707 927.7647939063255 60764346.560593
60.077425015363 0 81.639916890942 60.078197903525388982 .010531670881733178 81.649044728416379082 592.5766309 .005327667961870919 592.576630050364 6459158676.746339
36.800966049655 0 43.389649034063 36.802889529289609993 .002261122427425817 43.391003560674015305 293.7372273 .002644381079693549 293.7372271959682 956823846.539901
75.975352772302 0 179.997771487753 14.402365789075887732 .002021046465612995 179.999440771645567232 6842945.6235417 61.573967313834190211 5603732.2812009141173 1181317136.036532
7.226780878364 0 160.809968779511 -56.51915729310626949 33.742869850536527084 143.859731963095060454 7709737.0619647 69.43349289388461064 5958660.2903382834656 -11978952955234.757892
3.886251327793 0 .003365258148 46.809843909316668201 179.996182587980211992 179.99510303142707207 14388097.8595141 129.41292518697564467 4960694.2672530512559 127510534378675.636221
22.5638815461 0 92.656027197162 3.504601673544211816 74.442871731040704334 112.386947176927138921 8268776.6328299 74.510308236012646787 6128471.472760805008 13921383920403.241935
63.66949377578 0 89.954613058191 -63.669493775736406783 179.731773933697767617 90.045387052860098319 19997291.121299 179.999999944856636723 .0144702323486 64249693867.587191
56.310719132311 0 155.158323803365 56.304258387808388716 .005380024608319352 155.162800127144988655 792.7231052 .00712853347104936 792.7231031643268 3166757036.355314
.002214721753 0 90.004938778767 .001604859709652937 6.860305943586887695 90.005167722849785647 763685.766878 6.883384651955295924 761850.0367143784825 161464618.434075
89.997429560505 0 178.514819864887 -65.276086928882025457 1.485324213672079264 179.999840618069374415 17243800.0650818 155.200325419504625617 2675288.8695852385016 1052024958156.601798
8.849455388939 0 129.673344478389 8.843107684651578467 .007694428892432052 129.674527758774555025 1099.6867173 .009911101886990484 1099.6867118166296 834605908.55832
53.483892345764 0 142.52471991661 -18.960904210068101428 39.172919840228105238 157.449049974579802578 8861654.1189795 79.820644367881779831 6262656.4247476698712 10546405425464.885156
11.898997917427 0 75.119044134969 11.899065303345823952 .000257501685735042 75.119097228635683489 29.0265121 .000261589547493973 29.0265120998992 37451833.144851
89.993552102933 0 125.229972203857 -89.994733015409121247 144.488804488957651172 90.281167517752702432 20003513.1221078 179.996242021687723698 418.3362298439258 -24758588597156.51604
.001219589977 0 90.001453909439 -.001481952497346118 168.126791394761751635 89.998812644101188609 18715788.8067849 168.69238502213376778 1246409.5704417916925 -1862773192.315824
)";

// [B] GeographicLib tests/geodtest.cpp: lat1 lon1 azi1 lat2 lon2 azi2 s12 a12 m12 M12 M21 S12.
const char* const kGeodtestCpp = R"(
35.60777 -139.44815 111.098748429560326 -11.17491 -69.95921 129.289270889708762 8935244.5604818305 80.50729714281974 6273170.2055303837 0.16606318447386067 0.16479116945612937 12841384694976.432
55.52454 106.05087 22.020059880982801 77.03196 197.18234 109.112041110671519 4105086.1713924406 36.892740690445894 3828869.3344387607 0.80076349608092607 0.80101006984201008 61674961290615.615
-21.97856 142.59065 -32.44456876433189 41.84138 98.56635 -41.84359951440466 8394328.894657671 75.62930491011522 6161154.5773110616 0.24816339233950381 0.24930251203627892 -6637997720646.717
-66.99028 112.2363 173.73491240878403 -12.70631 285.90344 2.512956620913668 11150344.2312080241 100.278634181155759 6289939.5670446687 -0.17199490274700385 -0.17722569526345708 -121287239862139.744
-17.42761 173.34268 -159.033557661192928 -15.84784 5.93557 -20.787484651536988 16076603.1631180673 144.640108810286253 3732902.1583877189 -0.81273638700070476 -0.81299800519154474 97825992354058.708
32.84994 48.28919 150.492927788121982 -56.28556 202.29132 48.113449399816759 16727068.9438164461 150.565799985466607 3147838.1910180939 -0.87334918086923126 -0.86505036767110637 -72445258525585.010
6.96833 52.74123 92.581585386317712 -7.39675 206.17291 90.721692165923907 17102477.2496958388 154.147366239113561 2772035.6169917581 -0.89991282520302447 -0.89986892177110739 -1311796973197.995
-50.56724 -16.30485 -105.439679907590164 -33.56571 -94.97412 -47.348547835650331 6455670.5118668696 58.083719495371259 5409150.7979815838 0.53053508035997263 0.52988722644436602 41071447902810.047
-58.93002 -8.90775 140.965397902500679 -8.91104 133.13503 19.255429433416599 11756066.0219864627 105.755691241406877 6151101.2270708536 -0.26548622269867183 -0.27068483874510741 -86143460552774.735
-68.82867 -74.28391 93.774347763114881 -50.63005 -8.36685 34.65564085411343 3956936.926063544 35.572254987389284 3708890.9544062657 0.81443963736383502 0.81420859815358342 -41845309450093.787
-10.62672 -32.0898 -86.426713286747751 5.883 -134.31681 -80.473780971034875 11470869.3864563009 103.387395634504061 6184411.6622659713 -0.23138683500430237 -0.23155097622286792 4198803992123.548
-21.76221 166.90563 29.319421206936428 48.72884 213.97627 43.508671946410168 9098627.3986554915 81.963476716121964 6299240.9166992283 0.13965943368590333 0.14152969707656796 10024709850277.476
-19.79938 -174.47484 71.167275780171533 -11.99349 -154.35109 65.589099775199228 2319004.8601169389 20.896611684802389 2267960.8703918325 0.93427001867125849 0.93424887135032789 -3935477535005.785
-11.95887 -116.94513 92.712619830452549 4.57352 7.16501 78.64960934409585 13834722.5801401374 124.688684161089762 5228093.177931598 -0.56879356755666463 -0.56918731952397221 -9919582785894.853
-87.85331 85.66836 -65.120313040242748 66.48646 16.09921 -4.888658719272296 17286615.3147144645 155.58592449699137 2635887.4729110181 -0.90697975771398578 -0.91095608883042767 42667211366919.534
1.74708 128.32011 -101.584843631173858 -11.16617 11.87109 -86.325793296437476 12942901.1241347408 116.650512484301857 5682744.8413270572 -0.44857868222697644 -0.44824490340007729 10763055294345.653
-25.72959 -144.90758 -153.647468693117198 -57.70581 -269.17879 -48.343983158876487 9413446.7452453107 84.664533838404295 6356176.6898881281 0.09492245755254703 0.09737058264766572 74515122850712.444
-41.22777 122.32875 14.285113402275739 -7.57291 130.37946 10.805303085187369 3812686.035106021 34.34330804743883 3588703.8812128856 0.82605222593217889 0.82572158200920196 -2456961531057.857
11.01307 138.25278 79.43682622782374 6.62726 247.05981 103.708090215522657 11911190.819018408 107.341669954114577 6070904.722786735 -0.29767608923657404 -0.29785143390252321 17121631423099.696
-29.47124 95.14681 -163.779130441688382 -27.46601 -69.15955 -15.909335945554969 13487015.8381145492 121.294026715742277 5481428.9945736388 -0.51527225545373252 -0.51556587964721788 104679964020340.318
)";

struct Case {
    double lat1, lon1, azi1, lat2, lon2, azi2, s12, m12;
};

std::vector<Case> geodtest_cases() {
    std::vector<Case> out;
    for (const auto& v : rows(kGeodTest, 10)) out.push_back({v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[8]});
    return out;
}

std::vector<Case> geographiclib_cases() {
    std::vector<Case> out;
    for (const auto& v : rows(kGeodtestCpp, 12)) out.push_back({v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[8]});
    return out;
}

void check_inverse(const Case& c, const std::string& what) {
    SCOPED_TRACE(what);
    const auto g = binnacle::geodesic_inverse({c.lat1, c.lon1}, {c.lat2, c.lon2});
    EXPECT_NEAR(g.distance_m, c.s12, kDistTol);
    EXPECT_GE(g.azimuth_deg, 0.0);
    EXPECT_LT(g.azimuth_deg, 360.0);
    EXPECT_GE(g.end_azimuth_deg, 0.0);
    EXPECT_LT(g.end_azimuth_deg, 360.0);
    const double e1 = std::abs(angdiff(g.azimuth_deg, c.azi1));
    const double e2 = std::abs(angdiff(g.end_azimuth_deg, c.azi2));
    if (std::abs(c.m12) >= 1.0) {
        EXPECT_LE(e1, kAziTol) << "azi1 " << g.azimuth_deg << " published " << c.azi1;
        EXPECT_LE(e2, kAziTol) << "azi2 " << g.end_azimuth_deg << " published " << c.azi2;
    } else {
        // Nearly conjugate end points (see the file comment): Karney's displacement measure.
        double err = std::max(e1, e2) * kDeg * std::abs(c.m12);
        if (c.lat1 + c.lat2 == 0.0) {
            const double s1 = std::abs(angdiff(g.azimuth_deg, c.azi2));
            const double s2 = std::abs(angdiff(g.end_azimuth_deg, c.azi1));
            err = std::min(err, std::max(s1, s2) * kDeg * std::abs(c.m12));
        }
        EXPECT_LE(err, kDistTol) << "azi1 " << g.azimuth_deg << " / " << c.azi1 << ", azi2 " << g.end_azimuth_deg
                                 << " / " << c.azi2 << ", m12 " << c.m12;
    }
}

void check_direct(const Case& c, const std::string& what) {
    SCOPED_TRACE(what);
    const auto p = binnacle::geodesic_direct({c.lat1, c.lon1}, c.azi1, c.s12);
    EXPECT_GE(p.position.lon_deg, -180.0);
    EXPECT_LT(p.position.lon_deg, 180.0);
    EXPECT_GE(p.azimuth_deg, 0.0);
    EXPECT_LT(p.azimuth_deg, 360.0);
    const double dlat = p.position.lat_deg - c.lat2;
    const double dlon = angdiff(p.position.lon_deg, c.lon2);
    const double north_m = dlat * kDeg * kMeanRadius;
    const double east_m = dlon * kDeg * kMeanRadius * std::cos(c.lat2 * kDeg);
    EXPECT_LE(std::hypot(north_m, east_m), kDistTol)
        << "lat2 " << p.position.lat_deg << " / " << c.lat2 << ", lon2 " << p.position.lon_deg << " / " << c.lon2;
    const double azi_err = angdiff(p.azimuth_deg, c.azi2) - dlon * std::sin(c.lat2 * kDeg);
    EXPECT_LE(std::abs(azi_err), kAziTol) << "azi2 " << p.azimuth_deg << " / " << c.azi2;
}

double dms(int d, int m, double s) { return d + m / 60.0 + s / 3600.0; }

}  // namespace

TEST(GeodesicPublished, GeodTestLinesInverse) {
    const auto cases = geodtest_cases();
    ASSERT_EQ(cases.size(), 30u);
    for (std::size_t i = 0; i < cases.size(); ++i) check_inverse(cases[i], "GeodTest line " + std::to_string(i + 1));
}

TEST(GeodesicPublished, GeodTestLinesDirect) {
    const auto cases = geodtest_cases();
    ASSERT_EQ(cases.size(), 30u);
    for (std::size_t i = 0; i < cases.size(); ++i) check_direct(cases[i], "GeodTest line " + std::to_string(i + 1));
}

TEST(GeodesicPublished, GeographicLibRegressionCasesInverse) {
    const auto cases = geographiclib_cases();
    ASSERT_EQ(cases.size(), 20u);
    for (std::size_t i = 0; i < cases.size(); ++i) check_inverse(cases[i], "geodtest.cpp case " + std::to_string(i + 1));
}

TEST(GeodesicPublished, GeographicLibRegressionCasesDirect) {
    const auto cases = geographiclib_cases();
    ASSERT_EQ(cases.size(), 20u);
    for (std::size_t i = 0; i < cases.size(); ++i) check_direct(cases[i], "geodtest.cpp case " + std::to_string(i + 1));
}

TEST(GeodesicPublished, ShortLinesAreWhatBearingsUse) {
    // The ship-scale lines of [A] (29 m to 1.1 km) on their own, so that a failure there is named.
    int n = 0;
    for (const auto& c : geodtest_cases()) {
        if (c.s12 > 2000.0) continue;
        ++n;
        check_inverse(c, "short GeodTest line of " + std::to_string(c.s12) + " m");
        check_direct(c, "short GeodTest line of " + std::to_string(c.s12) + " m");
    }
    EXPECT_EQ(n, 8);
}

TEST(GeodesicPublished, KarneyTable2Direct) {
    // [C] Table 2: φ1 = 40°, α1 = 30°, s12 = 10 000 km → φ2 = 41.79331020506°, λ12 = 137.84490004377°,
    // α2 = 149.09016931807° (published to 1e-11°).
    const auto p = binnacle::geodesic_direct({40.0, 0.0}, 30.0, 10e6);
    EXPECT_NEAR(p.position.lat_deg, 41.79331020506, 1e-11);
    EXPECT_NEAR(p.position.lon_deg, 137.84490004377, 1e-11);
    EXPECT_NEAR(p.azimuth_deg, 149.09016931807, 1e-11);
    // The same from another starting meridian: only the longitude difference matters.
    const auto q = binnacle::geodesic_direct({40.0, -170.0}, 30.0, 10e6);
    EXPECT_NEAR(q.position.lon_deg, 137.84490004377 - 170.0, 1e-11);
}

TEST(GeodesicPublished, KarneyTable3ShortInverse) {
    // [C] Table 3: φ1 = −30.12345°, φ2 = −30.12344°, λ12 = 0.00005° → α1 = 77.04353354237°,
    // α2 = 77.04350844913°, s12 = 4.944208 m. The table shows the short-line solution of the first
    // step; Karney states it is already accurate for a line this short. Checked to 1e-8° (1e-8° over
    // 5 m is 1 nm) and to the published 1 µm.
    const auto g = binnacle::geodesic_inverse({-30.12345, 0.0}, {-30.12344, 0.00005});
    EXPECT_NEAR(g.azimuth_deg, 77.04353354237, 1e-8);
    EXPECT_NEAR(g.end_azimuth_deg, 77.04350844913, 1e-8);
    EXPECT_NEAR(g.distance_m, 4.944208, 0.5e-6 + 1e-9);
}

TEST(GeodesicPublished, KarneyTables4to6NearlyAntipodalInverse) {
    // [C] Tables 4–6: φ1 = −30°, φ2 = 29.9°, λ12 = 179.8° → α1 = 161.89052473633°, α2 = 18.09073724574°,
    // s12 = 19 989 832.827610 m.
    const auto g = binnacle::geodesic_inverse({-30.0, 0.0}, {29.9, 179.8});
    EXPECT_NEAR(g.azimuth_deg, 161.89052473633, 1e-11);
    EXPECT_NEAR(g.end_azimuth_deg, 18.09073724574, 1e-11);
    EXPECT_NEAR(g.distance_m, 19989832.827610, 1e-6);
}

TEST(GeodesicPublished, GeodSolveManPageJfkToSingapore) {
    // [D] echo 40:38:23N 073:46:44W 01:21:33N 103:59:22E | GeodSolve -i -: -p 0
    //     003:18:29.9 177:29:09.2 15347628
    const GeoPosition jfk{dms(40, 38, 23), -dms(73, 46, 44)};
    const GeoPosition changi{dms(1, 21, 33), dms(103, 59, 22)};
    const double half_tenth_arcsec = 0.05 / 3600.0 + 1e-12;  // the printed precision, ±½ of 0.1"
    const auto g = binnacle::geodesic_inverse(jfk, changi);
    EXPECT_NEAR(g.azimuth_deg, dms(3, 18, 29.9), half_tenth_arcsec);
    EXPECT_NEAR(g.end_azimuth_deg, dms(177, 29, 9.2), half_tenth_arcsec);
    EXPECT_NEAR(g.distance_m, 15347628.0, 0.5);

    // The equally spaced waypoints of the same page (GeodSolve -I ... -F: fractions i/10 of the route):
    // latitude, longitude and forward azimuth, each to 0.1".
    struct Waypoint {
        int lat_d, lat_m;
        double lat_s;
        char ns;
        int lon_d, lon_m;
        double lon_s;
        char ew;
        int az_d, az_m;
        double az_s;
    };
    const Waypoint published[] = {
        {40, 38, 23.0, 'N', 73, 46, 44.0, 'W', 3, 18, 29.9},  {54, 24, 51.3, 'N', 72, 25, 39.6, 'W', 4, 18, 44.1},
        {68, 7, 37.7, 'N', 69, 40, 42.9, 'W', 6, 44, 25.4},   {81, 38, 0.4, 'N', 58, 37, 53.9, 'W', 17, 28, 52.7},
        {83, 43, 26.0, 'N', 80, 37, 16.9, 'E', 156, 26, 0.4}, {70, 20, 29.2, 'N', 97, 1, 29.4, 'E', 172, 31, 56.4},
        {56, 38, 36.0, 'N', 100, 14, 47.6, 'E', 175, 26, 10.5}, {42, 52, 37.1, 'N', 101, 43, 37.2, 'E', 176, 34, 28.6},
        {29, 3, 57.0, 'N', 102, 39, 34.8, 'E', 177, 7, 35.2}, {15, 13, 18.6, 'N', 103, 22, 8.0, 'E', 177, 23, 44.7},
        {1, 21, 33.0, 'N', 103, 59, 22.0, 'E', 177, 29, 9.2},
    };
    for (int i = 1; i <= 10; ++i) {
        SCOPED_TRACE("waypoint " + std::to_string(i));
        const auto& w = published[i];
        const auto p = binnacle::geodesic_direct(jfk, g.azimuth_deg, g.distance_m * i / 10.0);
        const double lat = (w.ns == 'N' ? 1 : -1) * dms(w.lat_d, w.lat_m, w.lat_s);
        const double lon = (w.ew == 'E' ? 1 : -1) * dms(w.lon_d, w.lon_m, w.lon_s);
        EXPECT_NEAR(p.position.lat_deg, lat, half_tenth_arcsec);
        EXPECT_NEAR(angdiff(p.position.lon_deg, lon), 0.0, half_tenth_arcsec);
        EXPECT_NEAR(angdiff(p.azimuth_deg, dms(w.az_d, w.az_m, w.az_s)), 0.0, half_tenth_arcsec);
    }
}
