#!/usr/bin/env bash
# The two-host deployment with 1 %, 5 % and 20 % of the UDP datagrams between
# the hosts dropped (nftables in each namespace: this kernel has no netem),
# 6 s each, between 6 s without loss before and after. Reported per stretch:
# how many samples got a valid answer at the MCU, how many only invalid ones,
# how many none, and the valid answers' age at the MCU and by the bridge's
# stamp. Asserted: no valid answer older than the bridge's max_age_ms (30 ms)
# by its stamp, and without loss at least 95 % valid — also after the 20 %
# stretch. The age at the MCU is reported, not asserted: it adds the serial
# link, the bridge's read of it and the simulated MCU's own scheduling on a
# shared machine (once 116 ms more than the bridge's stamp, at 20 % loss).
# Needs root and nft: skips (77) without them.
source "$(dirname "$0")/lib.sh" "$1" "$2" 73
use_two_hosts lossy
command -v nft > /dev/null || skip_without_tool "packet loss needs nftables (apt install nftables)"

# set_loss PERMILLE: each namespace drops that share of the UDP datagrams it
# receives from the other (not its own loopback traffic).
set_loss() {
  local ns
  for ns in "$NS_BRIDGE" "$NS_COMPANION"; do
    ip netns exec "$ns" nft flush ruleset
    if [[ $1 -gt 0 ]]; then
      ip netns exec "$ns" nft -f - <<< "table inet lossy {
        chain input {
          type filter hook input priority 0; policy accept;
          iifname != \"lo\" meta l4proto udp numgen random mod 1000 < $1 drop
        }
      }"
    fi
  done
}

make_walk NW:2,LW:40
walk_in_stretches 6 set_loss none:0 1%:10 5%:50 20%:200 none-after:0
expect_valid_share none 95 "without loss"
expect_valid_share none-after 95 "without loss"
echo "PASSED"
