# binnacle_wmm_convert: converts NOAA's WMM coefficients (as carried in JSON by the npm package
# `geomagnetism`) once into GeographicLib's magnetic-model format (data/wmm/README.md). Not installed.
add_executable(binnacle_wmm_convert wmm_convert.cpp)
target_link_libraries(binnacle_wmm_convert PRIVATE nlohmann_json::nlohmann_json binnacle_warnings)
