#!/usr/bin/env bash
# rviz renders the wave off-screen: the snapshot PNG shows standing (blue) dominoes, live (on
# the caller's ROS_MASTER_URI) and from a recorded bag at T = 4 s (replay.launch; --at out of
# range is refused with the allowed range).
set -euo pipefail
repo=$(cd "$(dirname "$0")/../.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export ROS_HOME=$tmp
check() {
  /usr/bin/python3 - "$1" <<'PY'
import sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.image as mpimg
img = mpimg.imread(sys.argv[1])
if img.ndim == 2:   # a grey image: rviz drew nothing coloured
    print("snapshot has no colour at all")
    sys.exit(1)
r, g, b = img[:, :, 0], img[:, :, 1], img[:, :, 2]
blue = ((b > 0.45) & (b > r + 0.25) & (b > g + 0.15)).sum()
print("image %dx%d, domino-blue pixels: %d" % (img.shape[1], img.shape[0], blue))
sys.exit(0 if blue > 2000 else 1)
PY
}
free_port() { /usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])'; }
# rviz on llvmpipe needs several seconds before it draws, much longer on its first start on a
# fresh machine (font and shader caches): the script waits until the 3D view is drawn, and a
# second attempt waits longer. The script uses the caller's ROS_MASTER_URI.
live_ok=0
for wait_s in 10 30; do
  export ROS_MASTER_URI=http://127.0.0.1:$(free_port)
  "$repo/scripts/rviz_snapshot.sh" "$tmp/snap.png" "$wait_s" auto_push:=false count:=12
  grep -q "ROS_MASTER_URI=$ROS_MASTER_URI" "$tmp/rviz_snapshot.log" \
    || { echo "FAIL: rviz_snapshot.sh did not use the caller's ROS_MASTER_URI $ROS_MASTER_URI"; exit 1; }
  if check "$tmp/snap.png"; then live_ok=1; break; fi
done
if [ "$live_ok" != 1 ]; then
  cp "$tmp/snap.png" /tmp/domino_sim_failed_snapshot.png || true
  echo "FAIL: no dominoes in the snapshot (kept as /tmp/domino_sim_failed_snapshot.png)"
  exit 1
fi
echo "live snapshot: ok"

# from a bag, at T = 4 s: a standing row recorded for ~6 s; the markers of t = 0 are out of
# the played second, so what rviz draws comes from the node's once-a-second refresh
export ROS_MASTER_URI=http://127.0.0.1:$(free_port)
roslaunch domino_sim wave.launch auto_push:=false count:=12 record:=true bag:="$tmp/standing.bag" >"$tmp/rec.log" 2>&1 &
rec=$!
sleep 9
kill -INT $rec; wait $rec || true
rosbag info "$tmp/standing.bag" | grep -E "^duration" || { tail "$tmp/rec.log"; echo "FAIL: no bag"; exit 1; }
code=0
"$repo/scripts/rviz_snapshot.sh" --bag "$tmp/standing.bag" --at 99 "$tmp/bad.png" 2>"$tmp/bad.txt" || code=$?
[ "$code" -eq 2 ] && grep -q "allowed \[0, " "$tmp/bad.txt" || { cat "$tmp/bad.txt"; echo "FAIL: --at out of range not refused"; exit 1; }
for wait_s in 10 30; do
  export ROS_MASTER_URI=http://127.0.0.1:$(free_port)
  "$repo/scripts/rviz_snapshot.sh" --bag "$tmp/standing.bag" --at 4 "$tmp/bag.png" "$wait_s"
  if check "$tmp/bag.png"; then echo "bag snapshot: ok"; echo PASS; exit 0; fi
done
cp "$tmp/bag.png" /tmp/domino_sim_failed_bag_snapshot.png || true
tail -20 "$tmp/rviz_snapshot.log"
echo "FAIL: no dominoes in the snapshot from the bag (kept as /tmp/domino_sim_failed_bag_snapshot.png)"
exit 1
