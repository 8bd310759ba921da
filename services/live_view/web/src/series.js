// A fixed window of the newest samples of a few series, for a uPlot chart.
export class SeriesWindow {
  constructor(seriesCount, capacity) {
    this.capacity = capacity;
    this.columns = Array.from({ length: seriesCount + 1 }, () => []);
  }
  push(timeS, values) {
    this.columns[0].push(timeS);
    values.forEach((v, i) => this.columns[i + 1].push(v));
    if (this.columns[0].length > this.capacity) {
      for (const column of this.columns) column.splice(0, column.length - this.capacity);
    }
  }
  // Trims what is older than `spanS` before the newest time.
  data(spanS) {
    const times = this.columns[0];
    if (times.length === 0) return this.columns;
    const newest = times[times.length - 1];
    let first = 0;
    while (first < times.length && times[first] < newest - spanS) first += 1;
    return this.columns.map((column) => column.slice(first));
  }
}
