#!/usr/bin/env bash
# scripts/fmu_pack.sh MODEL OBJDIR OUTDIR [RESOURCE...] — zips one FMU
# (FMI 2.0 §2.1 layout): modelDescription.xml from OBJDIR/fmu-xml-MODEL,
# binaries/linux64/MODEL.so, resources/rovers/<the rover files given>.
# Writes OUTDIR/MODEL.fmu (and leaves the unzipped tree in OUTDIR/MODEL/).
set -euo pipefail
model=$1 objdir=$2 out=$3
shift 3
tree=$out/$model
rm -rf "$tree" "$out/$model.fmu"
mkdir -p "$tree/binaries/linux64" "$tree/resources/rovers"
"$objdir/fmu-xml-$model" >"$tree/modelDescription.xml"
cp "$objdir/$model.so" "$tree/binaries/linux64/$model.so"
for r in "$@"; do
  cp "$r" "$tree/resources/rovers/"
done
# Python's zipfile (python3 is a dependency already), not the zip package.
(cd "$tree" && python3 -m zipfile -c "../$model.fmu" modelDescription.xml binaries resources)
echo "fmu: $out/$model.fmu"
