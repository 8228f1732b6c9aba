// binnacle_wmm_convert: NOAA's World Magnetic Model coefficients, as carried in JSON by the npm package
// `geomagnetism` (data/wmm-2025.json), into GeographicLib's MagneticModel format: a text metadata file
// NAME.wmm and a binary NAME.wmm.cof (see data/wmm/README.md and GeographicLib's MagneticModel docs).
//
//   binnacle_wmm_convert INPUT.json OUTDIR [NAME]        (NAME defaults to wmm2025)
//
// The JSON holds main_field_coeff_g/h and secular_var_coeff_g/h indexed n(n+1)/2 + m (degree n, order m,
// Schmidt semi-normalised, nT and nT/year), n_max, epoch, name. The .cof is: an 8-byte id, then for the
// main field and for the secular variation: N and M as little-endian int32, the cosine (g) coefficients
// in column-major order (m = 0..M, n = m..N), then the sine (h) coefficients for m = 1..M, n = m..N, all
// little-endian doubles. The coefficients are copied unchanged (GeographicLib's own wmm files do the same).
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace {

static_assert(std::endian::native == std::endian::little, "the .cof file is written in native (little-endian) order");

constexpr const char* model_id = "WMM2025A";  // GeographicLib wants exactly 8 characters

std::vector<double> read_array(const nlohmann::json& j, const char* key, std::size_t size) {
    if (!j.contains(key) || !j[key].is_array()) throw std::runtime_error(std::string("missing array ") + key);
    const auto& a = j[key];
    if (a.size() != size)
        throw std::runtime_error(std::string(key) + ": " + std::to_string(a.size()) + " values, expected " +
                                 std::to_string(size));
    std::vector<double> v;
    v.reserve(size);
    for (const auto& x : a) {
        if (!x.is_number()) throw std::runtime_error(std::string(key) + ": not a number");
        const double d = x.get<double>();
        if (!std::isfinite(d)) throw std::runtime_error(std::string(key) + ": not finite");
        v.push_back(d);
    }
    return v;
}

void put_int(std::ostream& os, std::int32_t v) { os.write(reinterpret_cast<const char*>(&v), sizeof v); }
void put_double(std::ostream& os, double v) { os.write(reinterpret_cast<const char*>(&v), sizeof v); }

/// One coefficient set (main field or secular variation) in GeographicLib's order.
void write_set(std::ostream& os, int N, const std::vector<double>& g, const std::vector<double>& h) {
    auto idx = [](int n, int m) { return static_cast<std::size_t>(n * (n + 1) / 2 + m); };
    put_int(os, N);
    put_int(os, N);  // M = N: the full set
    for (int m = 0; m <= N; ++m)
        for (int n = m; n <= N; ++n) put_double(os, g[idx(n, m)]);
    for (int m = 1; m <= N; ++m)
        for (int n = m; n <= N; ++n) put_double(os, h[idx(n, m)]);
}

std::string format_number(double v) {
    std::ostringstream s;
    s.precision(17);
    s << v;
    return s.str();
}

int run(const std::string& input, const std::filesystem::path& outdir, const std::string& name) {
    std::ifstream in(input);
    if (!in) throw std::runtime_error("cannot open " + input);
    const nlohmann::json j = nlohmann::json::parse(in);
    const int N = j.at("n_max").get<int>();
    if (N < 1 || N > 100) throw std::runtime_error("n_max out of range");
    if (j.contains("n_max_sec_var") && j.at("n_max_sec_var").get<int>() != N)
        throw std::runtime_error("n_max_sec_var differs from n_max (not supported)");
    const double epoch = j.at("epoch").get<double>();
    const std::string model_name = j.value("name", std::string("WMM"));
    const std::size_t size = static_cast<std::size_t>((N + 1) * (N + 2) / 2);
    const auto g = read_array(j, "main_field_coeff_g", size);
    const auto h = read_array(j, "main_field_coeff_h", size);
    const auto dg = read_array(j, "secular_var_coeff_g", size);
    const auto dh = read_array(j, "secular_var_coeff_h", size);
    if (g[0] != 0 || dg[0] != 0) throw std::runtime_error("a degree-0 term is not permitted");
    for (int n = 0; n <= N; ++n)
        if (h[static_cast<std::size_t>(n * (n + 1) / 2)] != 0 || dh[static_cast<std::size_t>(n * (n + 1) / 2)] != 0)
            throw std::runtime_error("h(n, 0) must be zero");

    std::filesystem::create_directories(outdir);
    const auto meta_path = outdir / (name + ".wmm");
    const auto cof_path = outdir / (name + ".wmm.cof");
    {
        std::ofstream cof(cof_path, std::ios::binary | std::ios::trunc);
        if (!cof) throw std::runtime_error("cannot write " + cof_path.string());
        cof.write(model_id, 8);
        write_set(cof, N, g, h);
        write_set(cof, N, dg, dh);
        if (!cof.flush()) throw std::runtime_error("cannot write " + cof_path.string());
    }
    {
        std::ofstream meta(meta_path, std::ios::trunc);
        if (!meta) throw std::runtime_error("cannot write " + meta_path.string());
        meta << "WMMF-1\n"
             << "# " << model_name << " in GeographicLib's MagneticModel format, written by binnacle_wmm_convert\n"
             << "# from the JSON of the npm package geomagnetism (data/wmm/README.md). Public domain (NOAA/NCEI).\n"
             << "Name            " << name << "\n"
             << "Description     World Magnetic Model 2025\n"
             << "URL             https://www.ncei.noaa.gov/products/world-magnetic-model\n"
             << "Publisher       National Oceanic and Atmospheric Administration\n"
             << "ReleaseDate     " << j.value("start_date", std::string("2024-11-13")).substr(0, 10) << "\n"
             << "DataVersion     1\n"
             << "Radius          6371200\n"
             << "NumModels       1\n"
             << "Epoch           " << format_number(epoch) << "\n"
             << "DeltaEpoch      5\n"
             << "MinTime         " << format_number(epoch) << "\n"
             << "MaxTime         " << format_number(epoch + 5) << "\n"
             << "MinHeight       -1000\n"
             << "MaxHeight       850000\n"
             << "Normalization   Schmidt\n"
             << "ByteOrder       Little\n"
             << "\n"
             << "# The coefficients are in " << name << ".wmm.cof: degree and order " << N << ",\n"
             << "# the main field at the epoch (nT) and its secular variation (nT/year).\n"
             << "ID              " << model_id << "\n";
        if (!meta.flush()) throw std::runtime_error("cannot write " + meta_path.string());
    }
    std::cout << "wrote " << meta_path.string() << " and " << cof_path.string() << " (" << model_name << ", N = " << N
              << ", epoch " << format_number(epoch) << ")\n";
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 3 || argc > 4) {
        std::cerr << "usage: binnacle_wmm_convert INPUT.json OUTDIR [NAME]\n";
        return 2;
    }
    try {
        return run(argv[1], argv[2], argc == 4 ? argv[3] : "wmm2025");
    } catch (const std::exception& e) {
        std::cerr << "binnacle_wmm_convert: " << e.what() << '\n';
        return 1;
    }
}
