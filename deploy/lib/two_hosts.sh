# Two "hosts" on one machine: network namespaces joined by a veth pair, the
# bridge computer at 10.77.0.1 and the companion computer at 10.77.0.2, with
# nothing else in them (no other interface, no address outside them).
# Sourced by deploy/two-host-demo.sh and the link-cut test.
#   two_hosts_up PREFIX    creates PREFIX-bridge and PREFIX-companion
#   two_hosts_namespaces PREFIX  the same namespaces without the veth pair
#   on_bridge CMD...       runs CMD in the bridge namespace (on_companion alike)
#   cut_link / restore_link
#   two_hosts_down         deletes both (the veth pair goes with them)

two_hosts_namespaces() {  # PREFIX: the two namespaces, without a link
  NS_BRIDGE=$1-bridge
  NS_COMPANION=$1-companion
  ip netns add "$NS_BRIDGE"
  ip netns add "$NS_COMPANION"
}
two_hosts_up() {
  two_hosts_namespaces "$1"
  ip link add veth-bridge netns "$NS_BRIDGE" type veth peer name veth-companion netns "$NS_COMPANION"
  local ns dev address
  for ns in "$NS_BRIDGE" "$NS_COMPANION"; do
    if [[ $ns == "$NS_BRIDGE" ]]; then dev=veth-bridge address=10.77.0.1; else dev=veth-companion address=10.77.0.2; fi
    ip -n "$ns" link set lo up
    ip -n "$ns" addr add "$address/24" dev "$dev"
    ip -n "$ns" link set "$dev" up
    # DDS discovery is multicast (239.255.0.1): it needs a route.
    ip -n "$ns" route add 224.0.0.0/4 dev "$dev"
  done
}
on_bridge() { ip netns exec "$NS_BRIDGE" "$@"; }
on_companion() { ip netns exec "$NS_COMPANION" "$@"; }
cut_link() { ip -n "$NS_BRIDGE" link set veth-bridge down; }
restore_link() {
  ip -n "$NS_BRIDGE" link set veth-bridge up
  ip -n "$NS_BRIDGE" route replace 224.0.0.0/4 dev veth-bridge
}
two_hosts_down() {
  ip netns del "$NS_BRIDGE" 2> /dev/null || true
  ip netns del "$NS_COMPANION" 2> /dev/null || true
}
