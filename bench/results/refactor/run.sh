#!/usr/bin/env bash
# run.sh BIN OUT: every number issue 40 asks to keep identical, run by
# the binary BIN into the folder OUT (from the repository's root; the
# independent sets are read from ../shared/lang/independent/).
set -u
BIN=$(realpath "$1"); mkdir -p "$2"; OUT=$(realpath "$2")
cd "$(dirname "$0")/../../.."
for f in testdata/lang/*.yaml ../shared/lang/independent/blind1/blind1.yaml; do
  n=$(basename $f .yaml)
  /usr/bin/time -f "$n %e s" $BIN --threads 1 bench lang --file $f --jobs 2 --out $OUT/lang-$n > $OUT/lang-$n.log 2>&1 || echo "lang $n failed"
done
/usr/bin/time -f "office-350 %e s" $BIN --threads 1 bench --scenarios bench/scenarios/office-350.yaml --variant full --jobs 2 --out $OUT/office-350 > $OUT/office-350.log 2>&1 || echo "office failed"
for d in office clinic warehouse school; do
  /usr/bin/time -f "deployment-$d %e s" $BIN --threads 1 bench --scenarios bench/scenarios/deployment-$d.yaml --variant full --jobs 2 --out $OUT/deployment-$d > $OUT/deployment-$d.log 2>&1 || echo "deployment $d failed"
done
echo ALLDONE
