// The newest gait/status of every service, one row each, with rates from
// the change of its counters.
const STATES = ["UNKNOWN", "STARTING", "RUNNING", "DEGRADED", "FAULT", "STOPPING"];

export class StatusTable {
  constructor(tbody) {
    this.tbody = tbody;
    this.rows = new Map();
  }

  add(status) {
    const key = `${status.service_name}@${status.host_name}`;
    let row = this.rows.get(key);
    if (!row) {
      row = { element: this.tbody.insertRow(), previous: null };
      row.element.dataset.service = status.service_name;
      for (let i = 0; i < 11; i += 1) row.element.insertCell();
      this.rows.set(key, row);
    }
    const seconds = row.previous ? Number(BigInt(status.host_time_ns) - BigInt(row.previous.host_time_ns)) / 1e9 : 0;
    const rate = (field) =>
      seconds > 0 ? (Number(BigInt(status[field]) - BigInt(row.previous[field])) / seconds).toFixed(0) : "–";
    const state = `SERVICE_${STATES[status.state] ?? status.state}`;
    const cells = [status.service_name, status.host_name, STATES[status.state] ?? String(status.state),
      rate("samples_in"), rate("samples_out"), String(status.samples_rejected), String(status.sequence_gaps),
      String(status.deadline_misses), `${status.latency_median_us.toFixed(0)} / ${status.latency_max_us.toFixed(0)}`,
      status.model_id, status.message];
    cells.forEach((text, i) => { row.element.cells[i].textContent = text; });
    row.element.cells[2].className = `state-${state}`;
    row.element.dataset.deadlineMisses = String(status.deadline_misses);
    row.previous = status;
  }
}
