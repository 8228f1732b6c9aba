# shellcheck shell=bash
# Sourced by tests/golden/run before every case (bash, in the repository root, with $GOLDEN_TMP set):
# helpers that build the state some cases start from, so that those cases stay one readable line.
# Their own output is discarded: the same commands, with their output, are cases of their own
# (readme.record-flow, readme.simulate-nmea), so a change in them is still caught there.
# A failing step stops the helper with its status, and its stderr is kept, so the case fails visibly.

# The compass record of the README's "Keeping the record" (vessel, standard compass, the swing of
# examples/swing.csv on 2026-11-28) in $BINNACLE_DB.
golden_record() {
    binnacle vessel add --name "Example" --imo 9074729 --call-sign SQXY >/dev/null &&
        binnacle compass add --vessel 9074729 --role standard --make "C. Plath" --position "monkey island" >/dev/null &&
        binnacle swing record examples/swing.csv --vessel 9074729 --date 2026-11-28 --place Szczecin \
            --adjuster "J. Kowalski" --corrector "B magnets;2;red forward;tray 3" >/dev/null
}

# golden_record, then the README's actualization a year later (dated 2027-11-20).
golden_record_actualized() {
    golden_record &&
        binnacle actualize --vessel 9074729 --course 045 --deviation 2.9E --hk-ratio 0.951 \
            --m-delta 0.5 --m-hk 0.01 --m-h 0.01 --m-lambda 0.01 --deviation-source "leading line" --observer "2/O" \
            --date 2027-11-20 >/dev/null
}

# The simulated voyage of examples/voyage.json (seed 1) as an NMEA log: $GOLDEN_TMP/voyage.nmea
# (about 21 MB, 385 000 lines; never printed whole).
golden_nmea_log() {
    binnacle simulate --nmea examples/voyage.json --seed 1 -o "$GOLDEN_TMP/voyage.nmea"
}
