#!/usr/bin/env bash
# runbench.sh BIN OUT: every number issue 40 asks to keep identical.
set -u
BIN=$1; OUT=$2; mkdir -p $OUT
cd /work/main
for f in testdata/lang/*.yaml ../shared/lang/independent/blind1/blind1.yaml; do
  n=$(basename $f .yaml)
  /usr/bin/time -f "$n %e s" $BIN --threads 1 bench lang --file $f --jobs 2 --out $OUT/lang-$n > $OUT/lang-$n.log 2>&1 || echo "lang $n failed"
done
/usr/bin/time -f "office-350 %e s" $BIN --threads 1 bench --scenarios bench/scenarios/office-350.yaml --variant full --jobs 2 --out $OUT/office-350 > $OUT/office-350.log 2>&1 || echo "office failed"
for d in office clinic warehouse school; do
  /usr/bin/time -f "deployment-$d %e s" $BIN --threads 1 bench --scenarios bench/scenarios/deployment-$d.yaml --variant full --jobs 2 --out $OUT/deployment-$d > $OUT/deployment-$d.log 2>&1 || echo "deployment $d failed"
done
echo ALLDONE
