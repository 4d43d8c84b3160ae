#!/bin/sh
# Encodes the edited plans of plan-src/ (Protobuf text) into the binary plan files the corpus
# runs (bad-plan-*.plan). Rerun after changing io/proto/plan.proto or a source; from anywhere.
set -e
here=$(cd "$(dirname "$0")" && pwd)
root=$here/../../..
for src in "$here"/plan-src/*.txtpb; do
  name=$(basename "$src" .txtpb)
  grep -v '^#' "$src" | protoc -I"$root/io/proto" -I"$root/io" --encode=corca.proto.PlanFile \
    "$root/io/proto/plan.proto" >"$here/$name.plan"
done
