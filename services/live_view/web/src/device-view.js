// One device's readouts and plots: gait phase, slope, mode with its
// probabilities and the mode button's label, validity and its reasons, and
// the IMU's sagittal channels, over the last WINDOW_S seconds.
import uPlot from "uplot";
import { SeriesWindow } from "./series.js";

const WINDOW_S = 10;
const CAPACITY = 200 * WINDOW_S * 2; // 200 Hz, with room for a faster replay
const MODES = ["LW", "SA", "SD"];
const STATUS = ["UNKNOWN", "FAULT", "CALIBRATING", "NOT_WALKING", "INPUT_GAP", "IMPLAUSIBLE", "VALID"];
const VALID = 6;
const CHECKS = { 128: "not finite", 256: "phase range", 512: "slope range", 1024: "mode range", 2048: "low confidence" };

export function statusText(status, failedChecks) {
  const name = STATUS[status] ?? `status ${status}`;
  if (!failedChecks) return name;
  const reasons = Object.entries(CHECKS)
    .filter(([bit]) => failedChecks & Number(bit))
    .map(([, text]) => text);
  return `${name}: ${reasons.join(", ") || `checks 0x${failedChecks.toString(16)}`}`;
}

const HEIGHT_PX = 190;

function chart(title, series, scales, axes, parent) {
  const options = {
    title,
    width: Math.max(parent.clientWidth, 320),
    height: HEIGHT_PX,
    scales: { x: { time: false }, ...scales },
    axes: [{ label: "bridge time (s)" }, ...axes],
    series: [{ label: "t (s)" }, ...series],
    legend: { live: false },
  };
  return new uPlot(options, [[]], parent);
}

export class DeviceView {
  constructor(deviceId, container) {
    this.deviceId = deviceId;
    this.originNs = null;
    this.phase = new SeriesWindow(1, CAPACITY);
    this.slope = new SeriesWindow(2, CAPACITY);
    this.mode = new SeriesWindow(5, CAPACITY);
    this.imu = new SeriesWindow(3, CAPACITY);
    this.labelMode = null;
    this.labelSlope = null;
    this.latestPhase = null;
    this.latestMode = null;

    this.root = document.createElement("section");
    this.root.className = "panel device";
    this.root.dataset.device = deviceId;
    this.root.innerHTML = `
      <h2>Device <span class="device-id"></span></h2>
      <div class="readouts">
        <div class="readout mode"><span class="label">mode</span><span class="value">–</span></div>
        <div class="readout phase"><span class="label">gait phase (%)</span><span class="value">–</span></div>
        <div class="readout slope"><span class="label">slope (°)</span><span class="value">–</span></div>
        <div class="readout validity phase-validity"><span class="label">phase estimate</span><span class="value">–</span></div>
        <div class="readout validity mode-validity"><span class="label">mode estimate</span><span class="value">–</span></div>
      </div>
      <div class="plots"></div>`;
    this.root.querySelector(".device-id").textContent = deviceId;
    container.appendChild(this.root);
    const plots = this.root.querySelector(".plots");
    // All four cells first, so that each chart is sized to its grid column.
    const cells = Array.from({ length: 4 }, () => plots.appendChild(document.createElement("div")));
    const cell = () => cells.shift();
    const modeTicks = { values: (u, ticks) => ticks.map((t) => MODES[t] ?? "") };
    this.charts = {
      phase: chart("Gait phase (valid estimates)", [{ label: "phase (%)", stroke: "#2563eb", points: { show: false } }],
        { y: { range: [0, 100] } }, [{ label: "%" }], cell()),
      slope: chart("Slope", [
        { label: "estimate (°)", stroke: "#7c3aed", points: { show: false } },
        { label: "label (°)", stroke: "#9ca3af", dash: [6, 4], points: { show: false } }],
        {}, [{ label: "°" }], cell()),
      mode: chart("Mode", [
        { label: "p(LW)", stroke: "#059669", points: { show: false } },
        { label: "p(SA)", stroke: "#d97706", points: { show: false } },
        { label: "p(SD)", stroke: "#dc2626", points: { show: false } },
        { label: "mode (valid)", stroke: "#111827", width: 2, scale: "mode", points: { show: false } },
        { label: "label", stroke: "#9ca3af", dash: [6, 4], scale: "mode", points: { show: false } }],
        { y: { range: [0, 1] }, mode: { range: [-0.2, 2.2] } },
        [{ label: "probability" }, { scale: "mode", side: 1, splits: [0, 1, 2], ...modeTicks, grid: { show: false } }],
        cell()),
      imu: chart("IMU, sagittal plane", [
        { label: "acc anterior (m/s²)", stroke: "#0891b2", points: { show: false } },
        { label: "acc proximal (m/s²)", stroke: "#4f46e5", points: { show: false } },
        { label: "gyro right (rad/s)", stroke: "#be185d", scale: "gyro", points: { show: false } }],
        {}, [{ label: "m/s²" }, { scale: "gyro", side: 1, label: "rad/s", grid: { show: false } }], cell()),
    };
  }

  resize() {
    for (const c of Object.values(this.charts)) c.setSize({ width: Math.max(c.root.parentElement.clientWidth, 320), height: HEIGHT_PX });
  }

  timeS(hostTimeNs) {
    const ns = BigInt(hostTimeNs);
    if (this.originNs === null) this.originNs = ns;
    return Number(ns - this.originNs) / 1e9;
  }

  addImu(sample) {
    this.imu.push(this.timeS(sample.host_time_ns), [sample.acc_mps2[0], sample.acc_mps2[1], sample.gyro_radps[2]]);
  }

  addPhase(estimate) {
    const valid = estimate.status === VALID;
    this.latestPhase = estimate;
    const t = this.timeS(estimate.source_host_time_ns);
    this.phase.push(t, [valid ? estimate.phase_percent : null]);
    this.slope.push(t, [valid ? estimate.slope_deg : null, this.labelSlope]);
  }

  addMode(estimate) {
    const valid = estimate.status === VALID;
    this.latestMode = estimate;
    const p = estimate.probabilities;
    this.mode.push(this.timeS(estimate.source_host_time_ns), [p[0], p[1], p[2], valid ? estimate.mode : null,
      this.labelMode]);
  }

  addLabel(label) {
    this.labelMode = label.mode;
    this.labelSlope = label.slope_known ? label.slope_deg : null;
  }

  render() {
    const phase = this.latestPhase;
    const mode = this.latestMode;
    const set = (selector, text, attributes = {}) => {
      const element = this.root.querySelector(selector);
      element.querySelector(".value").textContent = text;
      Object.assign(element.dataset, attributes);
    };
    if (phase) {
      const valid = phase.status === VALID;
      set(".phase", valid ? phase.phase_percent.toFixed(1) : "–", { sourceSeq: phase.source_seq, valid });
      set(".slope", valid ? phase.slope_deg.toFixed(1) : "–", { sourceSeq: phase.source_seq, valid });
      set(".phase-validity", statusText(phase.status, phase.failed_checks), { valid });
    }
    if (mode) {
      const valid = mode.status === VALID;
      set(".mode", valid ? MODES[mode.mode] : "–", { sourceSeq: mode.source_seq, valid, mode: MODES[mode.mode] });
      set(".mode-validity", statusText(mode.status, mode.failed_checks), { valid });
    }
    this.charts.phase.setData(this.phase.data(WINDOW_S));
    this.charts.slope.setData(this.slope.data(WINDOW_S));
    this.charts.mode.setData(this.mode.data(WINDOW_S));
    this.charts.imu.setData(this.imu.data(WINDOW_S));
  }
}
