# The library, one static target per subsystem (docs/architecture.md).
#
# binnacle_subsystem(NAME SOURCES file… [DEPENDS subsystem…] [LINK PUBLIC|PRIVATE target…]) makes the
# target binnacle_NAME (alias binnacle::NAME) from src/NAME/, with its public headers in
# include/binnacle/NAME/. DEPENDS lists the other subsystems it may include and links them PUBLIC: it is the
# layering rule, and scripts/check-layering reads these calls to check every #include against it.
function(binnacle_subsystem name)
  cmake_parse_arguments(PARSE_ARGV 1 sub "" "" "SOURCES;DEPENDS;LINK")
  list(TRANSFORM sub_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/${name}/)
  add_library(binnacle_${name} STATIC ${sub_SOURCES})
  add_library(binnacle::${name} ALIAS binnacle_${name})
  set_target_properties(binnacle_${name} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(binnacle_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>
    $<INSTALL_INTERFACE:include>)
  set(deps)
  foreach(dep IN LISTS sub_DEPENDS)
    list(APPEND deps binnacle::${dep})
  endforeach()
  target_link_libraries(binnacle_${name} PUBLIC ${deps} PRIVATE $<BUILD_INTERFACE:binnacle_warnings>)
  if(sub_LINK)
    target_link_libraries(binnacle_${name} ${sub_LINK})
  endif()
  # A subsystem's files are compiled four at a time as one translation unit (CMake's unity build): they
  # share the same heavy headers (Eigen, nlohmann-json, fmt), parsed and instantiated once a batch.
  set_target_properties(binnacle_${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 4)
  set_property(GLOBAL APPEND PROPERTY BINNACLE_SUBSYSTEMS binnacle_${name})
endfunction()

# The deviation model and everything a swing needs: angles and notation, errors, the calendar, the
# coefficients, the exact model (eq. (1)), the swing's least squares, the table, the conversions, the swing CSV, and the
# vocabulary types the other subsystems share (EarthField, CompassTable, CorrectorState, BarSide,
# GeoPosition).
binnacle_subsystem(core
  SOURCES error.cpp angle.cpp calendar.cpp coefficients.cpp least_squares.cpp model.cpp analysis.cpp table.cpp
          conversion.cpp csv_line.cpp swing_csv.cpp gnss_swing.cpp gnss_legs_csv.cpp json_input.cpp analysis_file.cpp
          coefficient_list.cpp text.cpp
  LINK PUBLIC fmt::fmt nlohmann_json::nlohmann_json PRIVATE Eigen3::Eigen)

# The operating system's I/O the rest shares: the atomic file write (temporary file, fsync, rename) and the
# child process runner (arguments, input, environment, deadline, output caps).
binnacle_subsystem(system
  SOURCES atomic_file.cpp process.cpp
  LINK PRIVATE fmt::fmt)

# The seed's single-course method: B and C from one course (eqs. (2)-(12)), H_k/H from the deflector,
# its accuracy (eqs. (13)-(16)); the observation file (what `observe` prints, read back by `actualize`).
binnacle_subsystem(single_course
  SOURCES single_course.cpp directive_force.cpp accuracy.cpp observation_file.cpp
  DEPENDS core)

# The ship's physics: the Poisson ship (the tests' referee), heel and the third equation, the correctors,
# the corrector settings for wanted coefficients, Airy's method guided; the ship file and the corrector files
# (JSON; json_fwd.hpp in the headers, hence nlohmann_json PUBLIC).
binnacle_subsystem(ship
  SOURCES simulator.cpp heel.cpp correctors.cpp correction.cpp adjustment.cpp adjustment_session.cpp ship_file.cpp corrector_file.cpp
  DEPENDS core
  LINK PUBLIC nlohmann_json::nlohmann_json PRIVATE Eigen3::Eigen)

# Deviation at sea: the Earth's field (WMM2025 through GeographicLib), the sun (ERFA), bearings and leading
# lines on WGS84 geodesics, heading references, B and C with the magnetic latitude.
binnacle_subsystem(sea
  SOURCES geomagnetism.cpp field_uncertainty.cpp sun.cpp bearing.cpp heading_reference.cpp observation.cpp latitude.cpp
          latitude_study.cpp known_current.cpp
  DEPENDS core
  LINK PRIVATE ${GeographicLib_LIBRARIES} PkgConfig::ERFA Eigen3::Eigen)
target_include_directories(binnacle_sea PRIVATE ${GeographicLib_INCLUDE_DIRS})
target_compile_definitions(binnacle_sea PRIVATE BINNACLE_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  BINNACLE_INSTALL_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/binnacle")

# The compass record: SQLite on disk, its JSON export and import.
binnacle_subsystem(record
  SOURCES sqlite.cpp record.cpp record_json.cpp entries.cpp
  DEPENDS core
  LINK PRIVATE SQLite::SQLite3 nlohmann_json::nlohmann_json)

# NMEA 0183: the parser (no allocation, no exception), the sentence writer (framing and checksum), and the
# sentences and Signal K deltas written back.
binnacle_subsystem(nmea
  SOURCES nmea.cpp sentence_writer.cpp heading_output.cpp
  DEPENDS core
  LINK PRIVATE nlohmann_json::nlohmann_json)

# Where NMEA comes from: files (plain and gzip), standard input, UDP, TCP; the time stamps of the lines.
binnacle_subsystem(nmea_io
  SOURCES nmea_source.cpp
  DEPENDS core nmea
  LINK PRIVATE ZLIB::ZLIB Threads::Threads)

# The deviation monitor on the NMEA feed: steady windows, the recursive estimate, alarms, the report; the legs
# of a GNSS swing found in a log (it reads the log through nmea_io), streamed to the monitor without a gyro (circle.cpp);
# the state file a restarted monitor resumes from (state.cpp: appended durably, compacted atomically through system).
binnacle_subsystem(monitor
  SOURCES monitor.cpp pairing.cpp windows.cpp solver.cpp alarms.cpp report.cpp report_format.cpp actualization.cpp
          variation.cpp gnss_log.cpp circle.cpp state.cpp
  DEPENDS core system single_course sea nmea nmea_io record
  LINK PRIVATE nlohmann_json::nlohmann_json Eigen3::Eigen)

# Simulations for teaching and verification: the simulated adjuster, the verification study, the voyage and
# its file (JSON).
binnacle_subsystem(simulation
  SOURCES simulated_adjuster.cpp study.cpp voyage.cpp voyage_track.cpp voyage_truth.cpp voyage_file.cpp gnss_legs.cpp
  DEPENDS core single_course ship sea nmea
  LINK PRIVATE ${GeographicLib_LIBRARIES} nlohmann_json::nlohmann_json)
target_include_directories(binnacle_simulation PRIVATE ${GeographicLib_INCLUDE_DIRS})

# The pictures (SVG with real text) and the deviation card (PDF and PNG through cairo, SVG direct).
binnacle_subsystem(render
  SOURCES svg_plot.cpp pictures.cpp deviation_card.cpp card_text.cpp card_layout.cpp card_cairo.cpp card_svg.cpp
  DEPENDS core single_course record
  LINK PRIVATE PkgConfig::CAIRO PkgConfig::FONTCONFIG)
# Two unity batches, the pictures and the card: `binnacle` (plot) uses the pictures only, and a batch that
# held both would bring the card's cairo code, and so cairo with X11, into the program that must not link it.
set_target_properties(binnacle_render PROPERTIES UNITY_BUILD_MODE GROUP)
set_source_files_properties(render/svg_plot.cpp render/pictures.cpp PROPERTIES UNITY_GROUP pictures)
set_source_files_properties(render/deviation_card.cpp render/card_text.cpp render/card_layout.cpp render/card_cairo.cpp
  render/card_svg.cpp PROPERTIES UNITY_GROUP card)

# Everything, for the CLI, the tests and the benchmarks.
add_library(binnacle INTERFACE)
add_library(binnacle::binnacle ALIAS binnacle)
get_property(all_subsystems GLOBAL PROPERTY BINNACLE_SUBSYSTEMS)
target_link_libraries(binnacle INTERFACE ${all_subsystems})
