#!/usr/bin/env bash
# The two-host deployment over a link that delays every datagram between the
# hosts (tests/integration/delay_link: this kernel has no netem), 6 s per
# stretch: no delay; a uniform 0-5 ms and 0-10 ms jitter each way (datagrams
# may be reordered); 10 ms plus 0-10 ms each way, so that many round trips
# exceed the bridge's 30 ms; the 10 ms jitter with 5 % loss; no delay again.
# Reported per stretch as in the lossy-network test: samples answered valid
# at the MCU, only invalid, or not at all, and the valid answers' age.
# Asserted: no valid answer older than the bridge's max_age_ms (30 ms) by its
# stamp, at least 95 % valid without delay (also after the rest), and at
# least 90 % with the 10 ms jitter alone.
# Needs root and TUN devices: skips (77) without them.
source "$(dirname "$0")/lib.sh" "$1" "$2" 83
use_two_hosts_over_delay_link jitter

make_walk NW:2,LW:46
walk_in_stretches 6 set_link none:0:0:0 jit-5ms:0:5:0 jit-10ms:0:10:0 10+10ms:10:10:0 jit+loss:0:10:5 \
  none-after:0:0:0
stop delay_link
grep "delay_link: .* -> .*packets" "$WORK/delay_link.log"
expect_valid_share none 95 "without delay"
expect_valid_share none-after 95 "without delay"
expect_valid_share jit-10ms 90 "with a 0-10 ms jitter"
echo "PASSED"
