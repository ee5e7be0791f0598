#!/usr/bin/env bash
# Builds the CSTNU Tool's DC checker (it.univr.di.cstnu.algorithms.STNU and the classes it
# needs) from a checkout of the Tool's public source, for scripts/bench to run beside stn. The
# Tool stays outside this project: this script only compiles it, with Debian's Java libraries
# (installed here when missing) and, for the few that Debian lacks, the small stand-ins in
# shim/ (ours: the annotations, the two interfaces of NetBeans' validation API that its labels
# implement for the editor, and an array binary heap with the API of jheaps' that the Tool's
# priority queue uses). Prints the class path to give scripts/bench:
#   bench/cstnu_tool/build.sh TOOL_SOURCE OUT_DIR
#   STN_CSTNU_TOOL=$(bench/cstnu_tool/build.sh ~/src/CSTNU-Tool /tmp/cstnu-tool) \
#     STN_CSTNU_JAVA=/usr/lib/jvm/temurin-25-jdk-amd64/bin/java scripts/bench --only STNU
# The Tool 5.0 needs Java 21 or later (STN_CSTNU_JAVAC names its javac, else the newest in
# /usr/lib/jvm).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
source_dir="$(cd "$1" && pwd)"
out="$2"
packages=(libjung-free-java libfastutil-java libargs4j-java libcommons-lang3-java libcommons-math3-java
          libslf4j-java libguava-java libjsr305-java)
missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done
if ((${#missing[@]} > 0)); then
  sudo=""
  [ "$(id -u)" -ne 0 ] && sudo=sudo
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
fi
javac="${STN_CSTNU_JAVAC:-$(ls -d /usr/lib/jvm/*/bin/javac | sort -V | tail -n 1)}"
jars=()
for jar in args4j fastutil commons-lang3 commons-math3 guava jung-api jung-graph-impl jung-io jung-algorithms \
           jsr305 slf4j-api; do
  jars+=("/usr/share/java/$jar.jar")
done
classpath="$(IFS=:; echo "${jars[*]}")"
rm -rf "$out/classes"
mkdir -p "$out/classes"
"$javac" -nowarn -proc:none -d "$out/classes" -cp "$classpath" -sourcepath "$source_dir/src/main/java:$here/shim" \
  "$source_dir/src/main/java/it/univr/di/cstnu/algorithms/STNU.java" >&2
echo "$(cd "$out" && pwd)/classes:$classpath"
