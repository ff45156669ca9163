#!/usr/bin/env bash
# make data: downloads the third-party mocap the paper's tasks use (the project ships none) on
# a machine with internet, into DATA_DIR (default data/external), in the layout the manifests
# of data/skills expect:
#   DATA_DIR/cmu/subjects/SS/SS.asf, SS_TT.amc     CMU Graphics Lab Motion Capture Database (ASF/AMC)
#   DATA_DIR/motion_imitation/dog_*_joint_pos.txt  google-research/motion_imitation key points
# Licences: CMU data is free for research and commercial use (do not resell the raw data);
# the dog key points (Zhang et al. 2018) are CC BY-NC 4.0. Already present files are kept.
set -euo pipefail
data_dir=${1:-data/external}
cmu_url=${CMU_URL:-http://mocap.cs.cmu.edu/allasfamc.zip}
mi_url=${MOTION_IMITATION_URL:-https://raw.githubusercontent.com/google-research/motion_imitation/master/retarget_motion/data}
mkdir -p "$data_dir"

fetch() {  # fetch URL FILE: download to FILE.part, then rename; a clear error when offline
  local url=$1 file=$2
  [ -s "$file" ] && return 0
  echo "fetch-data: $url -> $file" >&2
  if command -v curl >/dev/null; then
    curl -fsSL --retry 2 --connect-timeout 20 -o "$file.part" "$url" || {
      rm -f "$file.part"
      echo "fetch-data: error: cannot download '$url' (offline, or the site moved?)" >&2
      echo "hint: download it on a machine with internet and place it at '$file', then run make data again" >&2
      exit 3
    }
  else
    wget -q -O "$file.part" "$url" || {
      rm -f "$file.part"
      echo "fetch-data: error: cannot download '$url' (offline, or the site moved?)" >&2
      echo "hint: download it on a machine with internet and place it at '$file', then run make data again" >&2
      exit 3
    }
  fi
  mv "$file.part" "$file"
}

# CMU: the whole ASF/AMC collection (about 1 GB unpacked), unpacked to cmu/subjects/.
if [ ! -d "$data_dir/cmu/subjects" ]; then
  mkdir -p "$data_dir/cmu"
  fetch "$cmu_url" "$data_dir/cmu/allasfamc.zip"
  command -v unzip >/dev/null || { echo "fetch-data: error: unzip is missing" >&2; echo "hint: apt-get install unzip" >&2; exit 1; }
  rm -rf "$data_dir/cmu/unpack.tmp"
  unzip -q "$data_dir/cmu/allasfamc.zip" -d "$data_dir/cmu/unpack.tmp"
  subjects=$(find "$data_dir/cmu/unpack.tmp" -type d -name subjects | head -1)
  [ -n "$subjects" ] || { echo "fetch-data: error: no subjects/ folder in $cmu_url" >&2; exit 4; }
  mv "$subjects" "$data_dir/cmu/subjects"
  rm -rf "$data_dir/cmu/unpack.tmp" "$data_dir/cmu/allasfamc.zip"
fi

# motion_imitation: the dog key-point files the manifests name.
mkdir -p "$data_dir/motion_imitation"
for name in $(grep -ho "{data_dir}/motion_imitation/dog_[a-z0-9_]*\.txt" data/skills/*.yaml | sort -u | sed 's#.*/##'); do
  fetch "$mi_url/$name" "$data_dir/motion_imitation/$name"
done
echo "fetch-data: the paper's mocap is in $data_dir" >&2
