# live_view: every gaitdds topic, live, for Foxglove (ws://HOST:PORT) and the
# built-in page (http://HOST:PORT/) (docs/live-view.md). It only subscribes.
dds:
  profiles_file: ../qos/gaitdds_profiles.xml   # relative to this file
  domain_id: 0
log_level: info
status_period_ms: 1000
server:
  bind_address: 127.0.0.1     # loopback: only this computer; any other address needs a token
  port: 8765
  token: ""                   # >= 16 characters; clients add ?token=... to the page's or Foxglove's URL
  web_dir: ../../services/live_view/web   # the page's files, relative to this file
  max_clients: 8
client_limits:
  queue_messages: 2000        # per client; when full the oldest frame is dropped (and counted)
  max_rate_hz: 0              # per subscription; 0 = every sample (Foxglove), e.g. 50 for a slow screen
  slow_client_timeout_s: 5    # a client whose queue stays full this long is closed
  socket_buffer_kb: 256       # per client: the kernel's send buffer, and as much again in the WebSocket library
