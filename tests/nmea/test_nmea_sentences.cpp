// Every sentence, every field: published example sentences (each with its source; every checksum is the
// publisher's and genuine), null fields absent, E/W and N/S signs, status and mode letters, and the
// field values each parser refuses.
//
// Sources of the published examples:
//   [gpsd]    E. S. Raymond, "NMEA Revealed" v2.24 (gpsd project), www/NMEA.adoc — the examples of GGA,
//             HDT, RMC, ROT, VTG, XDR and ZDA.
//   [pynmea2] Knio/pynmea2, test/test_types.py — GGA, RMC, XDR, ZDA.
//   [minmea]  kosma/minmea, tests.c — valid_sentences_checksum (GGA, RMC, VTG, ZDA).
//   [marnav]  mariokonrad/marnav, test/marnav/nmea/Test_nmea_{hdg,hdm,rot}.cpp.
//   [signalk] SignalK/nmea0183-signalk, test/{HDG.js,THS.ts,ROT.js,XDR.js}.
#include <gtest/gtest.h>

#include "nmea_test_util.hpp"

namespace {

using namespace nmea_test;

// --------------------------------------------------------------------------------------------- HDG

TEST(NmeaHdg, MarnavExampleHeadingAndEastVariation) {
    const Hdg s = parse_as<Hdg>("$HCHDG,45.8,,,0.6,E*16");  // [marnav]
    EXPECT_EQ(s.talker, "HC");
    EXPECT_EQ(s.heading_deg, 45.8);
    EXPECT_FALSE(s.deviation_deg);  // null: absent, not 0.0
    EXPECT_EQ(s.variation_deg, 0.6);
}

TEST(NmeaHdg, SignalKExamplesEastIsPositiveWestNegative) {
    const Hdg e = parse_as<Hdg>("$INHDG,180,5,E,10,W*7F");  // [signalk]
    EXPECT_EQ(e.talker, "IN");
    EXPECT_EQ(e.heading_deg, 180.0);
    EXPECT_EQ(e.deviation_deg, 5.0);
    EXPECT_EQ(e.variation_deg, -10.0);
    const Hdg w = parse_as<Hdg>("$INHDG,180,5,W,10,W*6D");  // [signalk]
    EXPECT_EQ(w.deviation_deg, -5.0);
    EXPECT_EQ(w.variation_deg, -10.0);
    const Hdg sd = parse_as<Hdg>("$SDHDG,181.9,,,0.6,E*32");  // [signalk]
    EXPECT_EQ(sd.talker, "SD");
    EXPECT_EQ(sd.heading_deg, 181.9);
    EXPECT_FALSE(sd.deviation_deg);
    EXPECT_EQ(sd.variation_deg, 0.6);
    const Hdg h = parse_as<Hdg>("$HCHDG,51.5,,,,*73");  // [signalk] heading only
    EXPECT_EQ(h.heading_deg, 51.5);
    EXPECT_FALSE(h.deviation_deg);
    EXPECT_FALSE(h.variation_deg);
}

TEST(NmeaHdg, MarnavNullFieldsAreAbsent) {
    const Hdg empty = parse_as<Hdg>("$HCHDG,,,,,*6C");  // [marnav]
    EXPECT_FALSE(empty.heading_deg);
    EXPECT_FALSE(empty.deviation_deg);
    EXPECT_FALSE(empty.variation_deg);
    const Hdg dev = parse_as<Hdg>("$HCHDG,,5.8,W,,*18");  // [marnav]
    EXPECT_FALSE(dev.heading_deg);
    EXPECT_EQ(dev.deviation_deg, -5.8);
    EXPECT_FALSE(dev.variation_deg);
    const Hdg var = parse_as<Hdg>("$HCHDG,,,,5.8,W*18");  // [marnav]
    EXPECT_FALSE(var.deviation_deg);
    EXPECT_EQ(var.variation_deg, -5.8);
    EXPECT_FALSE(parse_as<Hdg>("$SDHDG,,,,,*70").heading_deg);  // [signalk]
}

TEST(NmeaHdg, DeviationAndVariationRules) {
    // Zero needs no letter; anything else without its letter is ambiguous, and so is a sign with one.
    EXPECT_EQ(parse_as<Hdg>(sentence("HCHDG,45.8,0.0,,0.6,E")).deviation_deg, 0.0);
    EXPECT_EQ(refusal(sentence("HCHDG,45.8,1.5,,0.6,E")), Reason::bad_field);
    EXPECT_EQ(refusal(sentence("HCHDG,45.8,-1.5,E,0.6,E")), Reason::bad_field);
    EXPECT_EQ(refusal(sentence("HCHDG,45.8,+1.5,E,0.6,E")), Reason::bad_field);
    EXPECT_EQ(refusal(sentence("HCHDG,45.8,1.5,N,0.6,E")), Reason::bad_field);
    EXPECT_EQ(refusal(sentence("HCHDG,45.8,1.5,EW,0.6,E")), Reason::bad_field);
    EXPECT_EQ(refusal(sentence("HCHDG,45.8,180.1,E,0.6,E")), Reason::bad_field);
    EXPECT_EQ(parse_as<Hdg>(sentence("HCHDG,45.8,180,W,,")).deviation_deg, -180.0);
    // A letter without a value is checked, then ignored.
    EXPECT_FALSE(parse_as<Hdg>(sentence("HCHDG,45.8,,E,,W")).deviation_deg);
    EXPECT_EQ(refusal(sentence("HCHDG,45.8,,X,,")), Reason::bad_field);
}

TEST(NmeaHdg, HeadingRange) {
    EXPECT_EQ(parse_as<Hdg>(sentence("HCHDG,0,,,,")).heading_deg, 0.0);
    EXPECT_EQ(parse_as<Hdg>(sentence("HCHDG,360.0,,,,")).heading_deg, 360.0);  // kept as sent
    EXPECT_EQ(refusal(sentence("HCHDG,360.01,,,,")), Reason::bad_field);
    EXPECT_EQ(refusal(sentence("HCHDG,-1,,,,")), Reason::bad_field);
    EXPECT_EQ(refusal(sentence("HCHDG,45.8,,,0.6")), Reason::truncated);
}

// --------------------------------------------------------------------------------------- HDM / HDT

TEST(NmeaHdm, MarnavExamples) {
    const Hdm s = parse_as<Hdm>("$HCHDM,45.8,M*10");  // [marnav]
    EXPECT_EQ(s.talker, "HC");
    EXPECT_EQ(s.heading_deg, 45.8);
    EXPECT_FALSE(parse_as<Hdm>("$HCHDM,,*4A").heading_deg);  // [marnav] empty
    EXPECT_EQ(refusal(sentence("HCHDM,45.8,T")), Reason::bad_field);
    EXPECT_EQ(refusal(sentence("HCHDM,45.8")), Reason::truncated);
}

TEST(NmeaHdt, GpsdExample) {
    const Hdt s = parse_as<Hdt>("$GPHDT,274.07,T*03");  // [gpsd]
    EXPECT_EQ(s.talker, "GP");
    EXPECT_EQ(s.heading_deg, 274.07);
    EXPECT_EQ(parse_as<Hdt>(sentence("HEHDT,0.5,")).heading_deg, 0.5);
    EXPECT_EQ(refusal(sentence("HEHDT,274.07,M")), Reason::bad_field);
    EXPECT_EQ(refusal(sentence("HEHDT,274.07,TT")), Reason::bad_field);
}

// --------------------------------------------------------------------------------------------- THS

TEST(NmeaThs, SignalKExamplesEveryMode) {
    const Ths a = parse_as<Ths>("$GPTHS,123.456,A*30");  // [signalk]
    EXPECT_EQ(a.talker, "GP");
    EXPECT_EQ(a.heading_deg, 123.456);
    EXPECT_EQ(a.mode, Mode::autonomous);
    EXPECT_EQ(parse_as<Ths>("$HETHS,90.0,E*10").mode, Mode::estimated);  // [signalk]
    EXPECT_EQ(parse_as<Ths>("$HETHS,90.0,M*18").mode, Mode::manual);     // [signalk]
    EXPECT_EQ(parse_as<Ths>("$HETHS,90.0,S*06").mode, Mode::simulator);  // [signalk]
    const Ths v = parse_as<Ths>("$HETHS,123.456,V*3D");                  // [signalk]
    EXPECT_EQ(v.mode, Mode::invalid);  // kept: the user of the value decides
    EXPECT_EQ(v.heading_deg, 123.456);
    const Ths empty = parse_as<Ths>("$SKTHS,,*57");  // [signalk]
    EXPECT_EQ(empty.talker, "SK");
    EXPECT_FALSE(empty.heading_deg);
    EXPECT_FALSE(empty.mode);
    EXPECT_EQ(refusal(sentence("HETHS,90.0,X")), Reason::bad_field);
    EXPECT_EQ(refusal(sentence("HETHS,90.0,a")), Reason::bad_field);
}

// --------------------------------------------------------------------------------------------- ROT

TEST(NmeaRot, PublishedExamples) {
    const Rot g = parse_as<Rot>("$HEROT,0.0,A*2B");  // [gpsd]
    EXPECT_EQ(g.talker, "HE");
    EXPECT_EQ(g.rate_deg_per_min, 0.0);
    EXPECT_EQ(g.status, Status::valid);
    EXPECT_EQ(parse_as<Rot>("$GPROT,35.6,A*01").rate_deg_per_min, 35.6);  // [signalk]
    EXPECT_EQ(parse_as<Rot>("$GPROT,1.0,A*30").rate_deg_per_min, 1.0);    // [marnav]
    const Rot empty = parse_as<Rot>("$GPROT,,*5E");                       // [marnav]
    EXPECT_FALSE(empty.rate_deg_per_min);
    EXPECT_FALSE(empty.status);
}

TEST(NmeaRot, NegativeIsToPort) {
    const Rot s = parse_as<Rot>(sentence("TIROT,-12.5,V"));
    EXPECT_EQ(s.talker, "TI");
    EXPECT_EQ(s.rate_deg_per_min, -12.5);
    EXPECT_EQ(s.status, Status::invalid);
    EXPECT_EQ(refusal(sentence("TIROT,-12.5,X")), Reason::bad_field);
}

// --------------------------------------------------------------------------------------------- RMC

TEST(NmeaRmc, GpsdExampleEveryField) {
    const Rmc s = parse_as<Rmc>("$GNRMC,001031.00,A,4404.13993,N,12118.86023,W,0.146,,100117,,,A*7B");  // [gpsd]
    EXPECT_EQ(s.talker, "GN");
    ASSERT_TRUE(s.time);
    EXPECT_EQ(s.time->hour, 0);
    EXPECT_EQ(s.time->minute, 10);
    EXPECT_EQ(s.time->second, 31.0);
    EXPECT_EQ(s.status, Status::valid);
    EXPECT_DOUBLE_EQ(*s.latitude_deg, 44.0 + 4.13993 / 60.0);
    EXPECT_DOUBLE_EQ(*s.longitude_deg, -(121.0 + 18.86023 / 60.0));
    EXPECT_EQ(s.speed_knots, 0.146);
    EXPECT_FALSE(s.course_true_deg);
    EXPECT_EQ(s.date, (Date{2017, 1, 10}));
    EXPECT_FALSE(s.variation_deg);
    EXPECT_EQ(s.mode, Mode::autonomous);
}

TEST(NmeaRmc, Pynmea2ExamplePreNmea23WithEastVariation) {
    const Rmc s = parse_as<Rmc>("$GPRMC,225446,A,4916.45,N,12311.12,W,000.5,054.7,191194,020.3,E*68");  // [pynmea2]
    EXPECT_EQ(s.time, (UtcTime{22, 54, 46.0}));
    EXPECT_NEAR(*s.latitude_deg, 49.274166666666666, 1e-12);     // pynmea2's own figures
    EXPECT_NEAR(*s.longitude_deg, -123.18533333333333, 1e-12);
    EXPECT_EQ(s.speed_knots, 0.5);
    EXPECT_EQ(s.course_true_deg, 54.7);
    EXPECT_EQ(s.date, (Date{1994, 11, 19}));  // yy 94 → 1994
    EXPECT_EQ(s.variation_deg, 20.3);
    EXPECT_FALSE(s.mode);  // 11 fields: no mode indicator before NMEA 2.3
}

TEST(NmeaRmc, MinmeaExamples) {
    const Rmc v = parse_as<Rmc>("$GPRMC,,V,,,,,,,,,,N*53");  // [minmea] no fix
    EXPECT_FALSE(v.time);
    EXPECT_EQ(v.status, Status::invalid);
    EXPECT_FALSE(v.latitude_deg);
    EXPECT_FALSE(v.longitude_deg);
    EXPECT_FALSE(v.speed_knots);
    EXPECT_FALSE(v.date);
    EXPECT_EQ(v.mode, Mode::not_valid);
    const Rmc s = parse_as<Rmc>("$GPRMC,123205.00,A,5106.94085,N,01701.51689,E,0.016,,280214,,,A*7B");  // [minmea]
    EXPECT_EQ(s.time, (UtcTime{12, 32, 5.0}));
    EXPECT_DOUBLE_EQ(*s.latitude_deg, 51.0 + 6.94085 / 60.0);
    EXPECT_DOUBLE_EQ(*s.longitude_deg, 17.0 + 1.51689 / 60.0);
    EXPECT_EQ(s.date, (Date{2014, 2, 28}));
}

TEST(NmeaRmc, SouthWestAndFieldChecks) {
    const Rmc s = parse_as<Rmc>(sentence("GPRMC,235959.999,A,3351.000,S,15112.600,E,12.3,359.9,311299,3.5,W,D"));
    EXPECT_EQ(s.time->hour, 23);
    EXPECT_DOUBLE_EQ(s.time->second, 59.999);
    EXPECT_DOUBLE_EQ(*s.latitude_deg, -(33.0 + 51.0 / 60.0));
    EXPECT_DOUBLE_EQ(*s.longitude_deg, 151.0 + 12.6 / 60.0);
    EXPECT_EQ(s.date, (Date{1999, 12, 31}));
    EXPECT_EQ(s.variation_deg, -3.5);
    EXPECT_EQ(s.mode, Mode::differential);
    // NMEA 4.1's 13th field (navigational status) is accepted and ignored.
    EXPECT_EQ(parse_as<Rmc>(sentence("GPRMC,120000,A,5430.0,N,01840.0,E,5.0,90.0,010626,,,A,S")).mode,
              Mode::autonomous);
    const auto bad = [](std::string_view body) { return refusal(sentence(body)); };
    EXPECT_EQ(bad("GPRMC,240000,A,,,,,,,010626,,"), Reason::bad_field);       // hour 24
    EXPECT_EQ(bad("GPRMC,126000,A,,,,,,,010626,,"), Reason::bad_field);       // minute 60
    EXPECT_EQ(bad("GPRMC,1200,A,,,,,,,010626,,"), Reason::bad_field);         // short time
    EXPECT_EQ(bad("GPRMC,120000.,A,,,,,,,010626,,"), Reason::bad_field);      // point without decimals
    EXPECT_EQ(bad("GPRMC,120000,A,,,,,,,290226,,"), Reason::bad_field);       // 29 Feb 2026
    EXPECT_EQ(bad("GPRMC,120000,A,,,,,,,310426,,"), Reason::bad_field);       // 31 April
    EXPECT_EQ(bad("GPRMC,120000,A,,,,,,,011326,,"), Reason::bad_field);       // month 13
    EXPECT_EQ(bad("GPRMC,120000,A,,,,,,,10126,,"), Reason::bad_field);        // five-digit date
    EXPECT_EQ(bad("GPRMC,120000,A,5460.0,N,,,,,010626,,"), Reason::bad_field);  // 60 minutes
    EXPECT_EQ(bad("GPRMC,120000,A,9100.0,N,,,,,010626,,"), Reason::bad_field);  // latitude 91
    EXPECT_EQ(bad("GPRMC,120000,A,5430.0,E,,,,,010626,,"), Reason::bad_field);  // E for a latitude
    EXPECT_EQ(bad("GPRMC,120000,A,5430.0,,,,,,010626,,"), Reason::bad_field);   // no hemisphere
    EXPECT_EQ(bad("GPRMC,120000,A,-5430.0,N,,,,,010626,,"), Reason::bad_field); // signed latitude
    EXPECT_EQ(bad("GPRMC,120000,A,,,18100.0,E,,,010626,,"), Reason::bad_field); // longitude 181
    EXPECT_EQ(bad("GPRMC,120000,X,,,,,,,010626,,"), Reason::bad_field);         // status X
    EXPECT_EQ(bad("GPRMC,120000,A,,,,,-1.0,,010626,,"), Reason::bad_field);     // negative speed
    EXPECT_EQ(bad("GPRMC,120000,A,,,,,,,010626,,,Q"), Reason::bad_field);       // mode Q
    EXPECT_EQ(bad("GPRMC,120000,A,,,,,,,010626,"), Reason::truncated);          // 10 fields
    // A leap second reads 60.
    EXPECT_EQ(parse_as<Rmc>(sentence("GPRMC,235960,A,,,,,,,311216,,")).time->second, 60.0);
}

// --------------------------------------------------------------------------------------------- GGA

TEST(NmeaGga, GpsdExampleEveryField) {
    const Gga s = parse_as<Gga>("$GNGGA,001043.00,4404.14036,N,12118.85961,W,1,12,0.98,1113.0,M,-21.3,M,,*47");  // [gpsd]
    EXPECT_EQ(s.talker, "GN");
    EXPECT_EQ(s.time, (UtcTime{0, 10, 43.0}));
    EXPECT_DOUBLE_EQ(*s.latitude_deg, 44.0 + 4.14036 / 60.0);
    EXPECT_DOUBLE_EQ(*s.longitude_deg, -(121.0 + 18.85961 / 60.0));
    EXPECT_EQ(s.fix_quality, 1);
    EXPECT_EQ(s.satellites, 12);
    EXPECT_EQ(s.hdop, 0.98);
    EXPECT_EQ(s.altitude_m, 1113.0);
    EXPECT_EQ(s.geoid_separation_m, -21.3);
    EXPECT_FALSE(s.dgps_age_s);
    EXPECT_FALSE(s.dgps_station);
}

TEST(NmeaGga, Pynmea2ExampleSouthEastAndStation) {
    const Gga s = parse_as<Gga>("$GPGGA,184353.07,1929.045,S,02410.506,E,1,04,2.6,100.00,M,-33.9,M,,0000*6D");  // [pynmea2]
    EXPECT_EQ(s.time->hour, 18);
    EXPECT_EQ(s.time->minute, 43);
    EXPECT_DOUBLE_EQ(s.time->second, 53.07);
    EXPECT_DOUBLE_EQ(*s.latitude_deg, -(19.0 + 29.045 / 60.0));
    EXPECT_DOUBLE_EQ(*s.longitude_deg, 24.0 + 10.506 / 60.0);
    EXPECT_EQ(s.satellites, 4);
    EXPECT_EQ(s.hdop, 2.6);
    EXPECT_EQ(s.altitude_m, 100.0);
    EXPECT_EQ(s.geoid_separation_m, -33.9);
    EXPECT_EQ(s.dgps_station, 0);
}

TEST(NmeaGga, MinmeaExamples) {
    const Gga none = parse_as<Gga>("$GPGGA,,,,,,0,00,99.99,,,,,,*48");  // [minmea]
    EXPECT_FALSE(none.time);
    EXPECT_FALSE(none.latitude_deg);
    EXPECT_EQ(none.fix_quality, 0);
    EXPECT_EQ(none.satellites, 0);
    EXPECT_EQ(none.hdop, 99.99);
    EXPECT_FALSE(none.altitude_m);
    EXPECT_FALSE(none.geoid_separation_m);
    const Gga s = parse_as<Gga>("$GPGGA,123204.00,5106.94086,N,01701.51680,E,1,06,3.86,127.9,M,40.5,M,,*51");  // [minmea]
    EXPECT_EQ(s.satellites, 6);
    EXPECT_EQ(s.altitude_m, 127.9);
    EXPECT_EQ(s.geoid_separation_m, 40.5);
}

TEST(NmeaGga, FieldChecks) {
    const Gga s = parse_as<Gga>(sentence("GPGGA,120000,5430.0,N,01840.0,E,2,09,1.1,-2.5,M,31.0,M,3.2,1023"));
    EXPECT_EQ(s.fix_quality, 2);
    EXPECT_EQ(s.altitude_m, -2.5);
    EXPECT_EQ(s.dgps_age_s, 3.2);
    EXPECT_EQ(s.dgps_station, 1023);
    const auto bad = [](std::string_view body) { return refusal(sentence(body)); };
    EXPECT_EQ(bad("GPGGA,120000,,,,,10,09,1.1,,M,,M,,"), Reason::bad_field);   // quality 10
    EXPECT_EQ(bad("GPGGA,120000,,,,,1,100,1.1,,M,,M,,"), Reason::bad_field);   // 100 satellites
    EXPECT_EQ(bad("GPGGA,120000,,,,,1,09,1.1,,F,,M,,"), Reason::bad_field);    // feet
    EXPECT_EQ(bad("GPGGA,120000,,,,,1,09,1.1,,M,,M,,1024"), Reason::bad_field);  // station 1024
    EXPECT_EQ(bad("GPGGA,120000,,,,,1,09,-1.1,,M,,M,,"), Reason::bad_field);   // negative HDOP
    EXPECT_EQ(bad("GPGGA,120000,,,,,1,09,1.1,,M,,M"), Reason::truncated);      // 12 fields
    // 13 fields is the short form gga_13_fields (ShortFormsOfRealDevices below).
}

// ------------------------------------------------------------------------------------ short forms

TEST(NmeaShortForms, SaabR4RmcWithTheModeWhereTheVariationLetterBelongs) {
    // gpsd's test/daemon/saab-r4.log, line 13, with its genuine checksum: 11 fields, the variation null
    // and the mode letter A in the 11th field (the variation's E/W).
    const std::string line = "$GPRMC,130711.00,A,5012.790800,N,00806.879600,W,0.5,3.0,010611,,A*6A";
    const ParseResult r = parse_sentence(line);
    ASSERT_TRUE(r.ok()) << name(r.reason());
    ASSERT_EQ(r.short_form(), ShortForm::rmc_no_variation_hemisphere);
    const Rmc& s = *r.get_if<Rmc>();
    EXPECT_EQ(s.time, (UtcTime{13, 7, 11.0}));
    EXPECT_EQ(s.status, Status::valid);
    EXPECT_DOUBLE_EQ(*s.latitude_deg, 50.0 + 12.7908 / 60.0);
    EXPECT_DOUBLE_EQ(*s.longitude_deg, -(8.0 + 6.8796 / 60.0));
    EXPECT_EQ(s.speed_knots, 0.5);
    EXPECT_EQ(s.course_true_deg, 3.0);
    EXPECT_EQ(s.date, (Date{2011, 6, 1}));
    EXPECT_FALSE(s.variation_deg);
    EXPECT_EQ(s.mode, Mode::autonomous);
    // Every mode letter but E (a hemisphere) is taken so; D is differential.
    EXPECT_EQ(parse_as<Rmc>(sentence("GPRMC,130711.00,A,5012.79,N,00806.87,W,0.5,3.0,010611,,D")).mode, Mode::differential);
    // The standard forms are not short forms: 11 fields with E/W or null, 12 with the mode.
    for (const char* body : {"GPRMC,130711.00,A,5012.79,N,00806.87,W,0.5,3.0,010611,,",
                             "GPRMC,130711.00,A,5012.79,N,00806.87,W,0.5,3.0,010611,,E",
                             "GPRMC,130711.00,A,5012.79,N,00806.87,W,0.5,3.0,010611,1.3,W",
                             "GPRMC,130711.00,A,5012.79,N,00806.87,W,0.5,3.0,010611,,,A"}) {
        const ParseResult standard = parse_sentence(sentence(body));
        ASSERT_TRUE(standard.ok()) << body;
        EXPECT_FALSE(standard.short_form()) << body;
    }
}

TEST(NmeaShortForms, SaabR4GgaOfThirteenFields) {
    // gpsd's test/daemon/saab-r4.log, line 11: 13 fields, the station ID left out.
    const ParseResult r = parse_sentence("$GPGGA,130711,5012.790800,N,00806.879600,W,2,,,,,,,*6A");
    ASSERT_TRUE(r.ok()) << name(r.reason());
    ASSERT_EQ(r.short_form(), ShortForm::gga_13_fields);
    const Gga& s = *r.get_if<Gga>();
    EXPECT_EQ(s.time, (UtcTime{13, 7, 11.0}));
    EXPECT_DOUBLE_EQ(*s.latitude_deg, 50.0 + 12.7908 / 60.0);
    EXPECT_DOUBLE_EQ(*s.longitude_deg, -(8.0 + 6.8796 / 60.0));
    EXPECT_EQ(s.fix_quality, 2);
    EXPECT_FALSE(s.satellites);
    EXPECT_FALSE(s.dgps_age_s);
    EXPECT_FALSE(s.dgps_station);
    // A 14-field GGA is the standard form.
    const ParseResult full = parse_sentence("$GPGGA,123204.00,5106.94086,N,01701.51680,E,1,06,3.86,127.9,M,40.5,M,,*51");
    ASSERT_TRUE(full.ok());
    EXPECT_FALSE(full.short_form());
}

TEST(NmeaShortForms, NearMissesAreStillRefused) {
    const auto bad = [](std::string_view body) { return refusal(sentence(body)); };
    // RMC: a variation with a value needs E/W, not a mode letter; the letter must be a mode letter; a
    // 12-field RMC keeps E/W in the 11th field; a 10-field RMC is short of the variation's letter.
    EXPECT_EQ(bad("GPRMC,130711.00,A,5012.79,N,00806.87,W,0.5,3.0,010611,1.3,A"), Reason::bad_field);
    EXPECT_EQ(bad("GPRMC,130711.00,A,5012.79,N,00806.87,W,0.5,3.0,010611,,X"), Reason::bad_field);
    EXPECT_EQ(bad("GPRMC,130711.00,A,5012.79,N,00806.87,W,0.5,3.0,010611,,a"), Reason::bad_field);
    EXPECT_EQ(bad("GPRMC,130711.00,A,5012.79,N,00806.87,W,0.5,3.0,010611,,AA"), Reason::bad_field);
    EXPECT_EQ(bad("GPRMC,130711.00,A,5012.79,N,00806.87,W,0.5,3.0,010611,,A,A"), Reason::bad_field);
    EXPECT_EQ(bad("GPRMC,130711.00,A,5012.79,N,00806.87,W,0.5,3.0,010611,"), Reason::truncated);
    // The rest of a short-form RMC is read as strictly as ever (minutes 61, month 13).
    EXPECT_EQ(bad("GPRMC,130711.00,A,5061.79,N,00806.87,W,0.5,3.0,010611,,A"), Reason::bad_field);
    EXPECT_EQ(bad("GPRMC,130711.00,A,5012.79,N,00806.87,W,0.5,3.0,011311,,A"), Reason::bad_field);
    // GGA: 12 fields is truncated; a 13-field GGA's fields are checked as ever.
    EXPECT_EQ(bad("GPGGA,130711,5012.790800,N,00806.879600,W,2,,,,,,"), Reason::truncated);
    EXPECT_EQ(bad("GPGGA,130711,5012.790800,N,00806.879600,W,12,,,,,,,"), Reason::bad_field);
    EXPECT_EQ(bad("GPGGA,130711,5012.790800,N,00806.879600,W,2,,,,F,,,"), Reason::bad_field);
    // The Saab lines with one wrong checksum digit.
    EXPECT_EQ(refusal("$GPRMC,130711.00,A,5012.790800,N,00806.879600,W,0.5,3.0,010611,,A*6B"), Reason::bad_checksum);
    EXPECT_EQ(refusal("$GPGGA,130711,5012.790800,N,00806.879600,W,2,,,,,,,*6B"), Reason::bad_checksum);
}

TEST(NmeaShortForms, CountedApartInParseStats) {
    // Two short forms, one standard RMC, one refusal: 4 lines, 3 parsed, 2 lenient.
    const std::string buffer =
        "$GPRMC,130711.00,A,5012.790800,N,00806.879600,W,0.5,3.0,010611,,A*6A\r\n"
        "$GPGGA,130711,5012.790800,N,00806.879600,W,2,,,,,,,*6A\r\n"
        "$GPRMC,225446,A,4916.45,N,12311.12,W,000.5,054.7,191194,020.3,E*68\r\n"
        "$GPGGA,130711,5012.790800,N,00806.879600,W,2,,,,,,*46\r\n";
    ParseStats stats;
    for_each_sentence(buffer, {}, stats, [](const Sentence&) {});
    EXPECT_EQ(stats.lines, 4U);
    EXPECT_EQ(stats.parsed_count(SentenceType::rmc), 2U);
    EXPECT_EQ(stats.parsed_count(SentenceType::gga), 1U);
    EXPECT_EQ(stats.refused_count(Reason::truncated), 1U);
    EXPECT_EQ(stats.lenient_count(ShortForm::rmc_no_variation_hemisphere), 1U);
    EXPECT_EQ(stats.lenient_count(ShortForm::gga_13_fields), 1U);
    EXPECT_EQ(stats.lenient_total(), 2U);
    ParseStats twice = stats;
    twice += stats;
    EXPECT_EQ(twice.lenient_count(ShortForm::gga_13_fields), 2U);
    EXPECT_EQ(name(ShortForm::rmc_no_variation_hemisphere), "rmc_no_variation_hemisphere");
    EXPECT_EQ(name(ShortForm::gga_13_fields), "gga_13_fields");
}

TEST(NmeaHdg, HeadingTextKeptAsSent) {
    EXPECT_EQ(parse_as<Hdg>(sentence("HCHDG,123.456,,,7.1,W")).heading_text.view(), "123.456");
    EXPECT_EQ(parse_as<Hdg>(sentence("HCHDG,360.0,,,,")).heading_text.view(), "360.0");
    EXPECT_EQ(parse_as<Hdg>("$INHDG,180,5,E,10,W*7F").heading_text.view(), "180");  // [signalk]
    EXPECT_EQ(parse_as<Hdg>(sentence("HCHDG,045.50,,,,")).heading_text.view(), "045.50");
    EXPECT_EQ(parse_as<Hdg>("$SDHDG,,,,,*70").heading_text.view(), "");  // [signalk] null heading
    // Longer than FieldText::capacity (23): not kept, the value still read.
    const Hdg padded = parse_as<Hdg>(sentence("HCHDG,000000000000000000000274.07,,,,"));
    EXPECT_EQ(padded.heading_deg, 274.07);
    EXPECT_EQ(padded.heading_text.view(), "");
    EXPECT_EQ(parse_as<Hdg>(sentence("HCHDG,00000000000000000274.07,,,,")).heading_text.view(),
              "00000000000000000274.07");  // exactly 23
}

// --------------------------------------------------------------------------------------------- VTG

TEST(NmeaVtg, GpsdExample) {
    const Vtg s = parse_as<Vtg>("$GPVTG,220.86,T,,M,2.550,N,4.724,K,A*34");  // [gpsd]
    EXPECT_EQ(s.course_true_deg, 220.86);
    EXPECT_FALSE(s.course_magnetic_deg);
    EXPECT_EQ(s.speed_knots, 2.55);
    EXPECT_EQ(s.speed_kmh, 4.724);
    EXPECT_EQ(s.mode, Mode::autonomous);
}

TEST(NmeaVtg, MinmeaExamples) {
    const Vtg s = parse_as<Vtg>("$GPVTG,,T,,M,0.016,N,0.030,K,A*27");  // [minmea]
    EXPECT_FALSE(s.course_true_deg);
    EXPECT_EQ(s.speed_knots, 0.016);
    EXPECT_EQ(s.speed_kmh, 0.03);
    const Vtg n = parse_as<Vtg>("$GPVTG,,,,,,,,,N*30");  // [minmea]
    EXPECT_FALSE(n.speed_knots);
    EXPECT_EQ(n.mode, Mode::not_valid);
}

TEST(NmeaVtg, OlderFormAndChecks) {
    const Vtg s = parse_as<Vtg>(sentence("GPVTG,054.7,034.4,005.5,010.2"));  // before NMEA 3.01
    EXPECT_EQ(s.course_true_deg, 54.7);
    EXPECT_EQ(s.course_magnetic_deg, 34.4);
    EXPECT_EQ(s.speed_knots, 5.5);
    EXPECT_EQ(s.speed_kmh, 10.2);
    EXPECT_FALSE(s.mode);
    EXPECT_FALSE(parse_as<Vtg>(sentence("GPVTG,054.7,T,034.4,M,005.5,N,010.2,K")).mode);  // 8 fields
    EXPECT_EQ(refusal(sentence("GPVTG,054.7,T,034.4,M,005.5,N")), Reason::truncated);
    EXPECT_EQ(refusal(sentence("GPVTG,054.7,034.4,005.5")), Reason::truncated);
    EXPECT_EQ(refusal(sentence("GPVTG,054.7,T,034.4,T,005.5,N,010.2,K,A")), Reason::bad_field);
    EXPECT_EQ(refusal(sentence("GPVTG,054.7,T,034.4,M,005.5,K,010.2,N,A")), Reason::bad_field);
}

// --------------------------------------------------------------------------------------------- ZDA

TEST(NmeaZda, GpsdAndMinmeaExample) {
    const Zda s = parse_as<Zda>("$GPZDA,160012.71,11,03,2004,-1,00*7D");  // [gpsd], [minmea]
    EXPECT_EQ(s.time->hour, 16);
    EXPECT_EQ(s.time->minute, 0);
    EXPECT_DOUBLE_EQ(s.time->second, 12.71);
    EXPECT_EQ(s.date, (Date{2004, 3, 11}));
    EXPECT_EQ(s.zone_hours, -1);
    EXPECT_EQ(s.zone_minutes, 0);
}

TEST(NmeaZda, Pynmea2ExampleWithoutChecksum) {
    // pynmea2 parses it with check=False: without a checksum it needs require_checksum off.
    const std::string_view line = "$GPZDA,010203.05,06,07,2008,-08,30";  // [pynmea2]
    EXPECT_EQ(refusal(line), Reason::missing_checksum);
    const Zda s = parse_as<Zda>(line, {.require_checksum = false});
    EXPECT_DOUBLE_EQ(s.time->seconds_of_day(), 1 * 3600 + 2 * 60 + 3.05);
    EXPECT_EQ(s.date, (Date{2008, 7, 6}));
    EXPECT_EQ(s.zone_hours, -8);
    EXPECT_EQ(s.zone_minutes, 30);
}

TEST(NmeaZda, DateAllOrNothingAndChecks) {
    const Zda s = parse_as<Zda>(sentence("GPZDA,120000,,,,,"));
    EXPECT_FALSE(s.date);
    EXPECT_FALSE(s.zone_hours);
    EXPECT_FALSE(s.zone_minutes);
    EXPECT_EQ(parse_as<Zda>(sentence("GPZDA,120000,29,02,2024,+05,45")).zone_hours, 5);
    const auto bad = [](std::string_view body) { return refusal(sentence(body)); };
    EXPECT_EQ(bad("GPZDA,120000,11,,2004,,"), Reason::bad_field);    // month missing
    EXPECT_EQ(bad("GPZDA,120000,29,02,2023,,"), Reason::bad_field);  // not a leap year
    EXPECT_EQ(bad("GPZDA,120000,11,03,04,,"), Reason::bad_field);    // two-digit year
    EXPECT_EQ(bad("GPZDA,120000,11,03,2004,14,"), Reason::bad_field);
    EXPECT_EQ(bad("GPZDA,120000,11,03,2004,-,"), Reason::bad_field);
    EXPECT_EQ(bad("GPZDA,120000,11,03,2004,1,60"), Reason::bad_field);
    EXPECT_EQ(bad("GPZDA,120000,11,03,2004,1"), Reason::truncated);
}

TEST(NmeaZda, FractionOfASecondKeepsNineDecimalsAndNeverReaches61) {
    // Eighteen nines would round to 1.0 in a double: the fraction is truncated to 1 ns instead.
    const Zda leap = parse_as<Zda>(sentence("GPZDA,235960.999999999999999999,31,12,2016,,"));
    EXPECT_LT(leap.time->second, 61.0);
    EXPECT_DOUBLE_EQ(leap.time->second, 60.999999999);
    const Zda last = parse_as<Zda>(sentence("GPZDA,235959.99999999999999,,,,,"));
    EXPECT_LT(last.time->second, 60.0);
    EXPECT_DOUBLE_EQ(parse_as<Zda>(sentence("GPZDA,120000.123456789987,,,,,")).time->second, 0.123456789);
}

// --------------------------------------------------------------------------------------------- XDR

TEST(NmeaXdr, GpsdMagnetometerExample) {
    const Xdr s = parse_as<Xdr>("$HCXDR,A,171,D,PITCH,A,-37,D,ROLL,G,367,,MAGX,G,2420,,MAGY,G,-8984,,MAGZ*41");  // [gpsd]
    EXPECT_EQ(s.talker, "HC");
    ASSERT_EQ(s.count, 5);
    EXPECT_EQ(s.measurements[0].type, 'A');
    EXPECT_EQ(s.measurements[0].value, 171.0);
    EXPECT_EQ(s.measurements[0].unit, 'D');
    EXPECT_EQ(s.measurements[0].name.view(), "PITCH");
    EXPECT_EQ(s.measurements[2].type, 'G');
    EXPECT_EQ(s.measurements[2].unit, '\0');  // null unit
    EXPECT_EQ(s.measurements[2].name.view(), "MAGX");
    const XdrMagnetometer m = magnetometer(s);
    EXPECT_TRUE(m.any());
    EXPECT_EQ(m.x, 367.0);
    EXPECT_EQ(m.y, 2420.0);
    EXPECT_EQ(m.z, -8984.0);
    EXPECT_FALSE(m.total);
    EXPECT_EQ(m.pitch_deg, 171.0);
    EXPECT_EQ(m.roll_deg, -37.0);
}

TEST(NmeaXdr, Pynmea2AndSignalKExamples) {
    const Xdr s = parse_as<Xdr>("$YXXDR,A,-64.437,M,N,A,054.454,D,E,C,17.09,C,T-N1052*46");  // [pynmea2]
    EXPECT_EQ(s.talker, "YX");
    ASSERT_EQ(s.view().size(), 3U);
    EXPECT_EQ(s.view()[0].value, -64.437);
    EXPECT_EQ(s.view()[0].unit, 'M');
    EXPECT_EQ(s.view()[0].name.view(), "N");
    EXPECT_EQ(s.view()[1].value, 54.454);
    EXPECT_EQ(s.view()[2].type, 'C');
    EXPECT_EQ(s.view()[2].name.view(), "T-N1052");
    EXPECT_FALSE(magnetometer(s).any());
    const Xdr t = parse_as<Xdr>("$YXXDR,C,7,C*54");  // [signalk]: the last quadruplet without its name
    ASSERT_EQ(t.count, 1);
    EXPECT_EQ(t.measurements[0].value, 7.0);
    EXPECT_EQ(t.measurements[0].name.size, 0);
}

TEST(NmeaXdr, MagnetometerNamesAndLimits) {
    const Xdr s = parse_as<Xdr>(sentence("IIXDR,G,-12.5,,magx,G,,,MAGY,G,48000,,MAGT,C,20.5,C,MAGZ"));
    const XdrMagnetometer m = magnetometer(s);
    EXPECT_EQ(m.x, -12.5);  // case-insensitive names
    EXPECT_FALSE(m.y);      // null value
    EXPECT_EQ(m.total, 48000.0);
    EXPECT_FALSE(m.z);      // a temperature named MAGZ is not a magnetometer axis
    const auto bad = [](std::string_view body) { return refusal(sentence(body)); };
    EXPECT_EQ(bad("IIXDR,G,1,,MAGX,G,2"), Reason::truncated);  // an incomplete quadruplet
    EXPECT_EQ(bad("IIXDR,G,1,,MAGX,G"), Reason::truncated);
    EXPECT_EQ(parse_as<Xdr>(sentence("IIXDR,G,1,,MAGX,G,2,")).count, 2);  // only the last name missing
    EXPECT_EQ(bad("IIXDR"), Reason::truncated);
    EXPECT_EQ(bad("IIXDR,GG,1,,MAGX"), Reason::bad_field);
    EXPECT_EQ(bad("IIXDR,G,1,DD,MAGX"), Reason::bad_field);
    EXPECT_EQ(bad("IIXDR,G,1e3,,MAGX"), Reason::bad_field);
    EXPECT_EQ(bad("IIXDR,G,1,,ABCDEFGHIJKLMNOP"), Reason::bad_field);  // 16-character name
    EXPECT_EQ(parse_as<Xdr>(sentence("IIXDR,G,1,,ABCDEFGHIJKLMNO")).measurements[0].name.view(),
              "ABCDEFGHIJKLMNO");  // 15 fits
    // Xdr::capacity quadruplets fit, one more is refused (only possible beyond 82 characters or with
    // empty quadruplets).
    std::string body = "IIXDR";
    for (std::size_t i = 0; i < Xdr::capacity; ++i) body += ",,,,";
    EXPECT_EQ(parse_as<Xdr>(sentence(body), {.max_length = 0}).count, Xdr::capacity);
    EXPECT_EQ(refusal(sentence(body + ",,,,"), {.max_length = 0}), Reason::bad_field);
}

// ---------------------------------------------------------------------------------------- numbers

TEST(NmeaNumbers, ExactDecimalsAndLongNumbers) {
    EXPECT_EQ(parse_as<Rot>(sentence("TIROT,0.1,A")).rate_deg_per_min, 0.1);
    EXPECT_EQ(parse_as<Rot>(sentence("TIROT,-.5,A")).rate_deg_per_min, -0.5);
    EXPECT_EQ(parse_as<Rot>(sentence("TIROT,7.,A")).rate_deg_per_min, 7.0);
    EXPECT_EQ(parse_as<Rot>(sentence("TIROT,+3,A")).rate_deg_per_min, 3.0);
    EXPECT_EQ(parse_as<Rot>(sentence("TIROT,123.4567890123456789012,A")).rate_deg_per_min,
              123.4567890123456789012);  // more than 19 digits: from_chars, still exact
    EXPECT_EQ(parse_as<Hdt>(sentence("HEHDT,0000000000000000000000274.07,T"), {.max_length = 0}).heading_deg, 274.07);
}

}  // namespace
