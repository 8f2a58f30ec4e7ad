// The report's charts: Chart.js with only the pieces a report uses, so the bundle stays small.
import {
  BarController,
  BarElement,
  CategoryScale,
  Chart,
  Legend,
  LinearScale,
  Tooltip,
  type ChartDataset,
} from 'chart.js';

Chart.register(BarController, BarElement, CategoryScale, LinearScale, Legend, Tooltip);

export const colors = {
  ok: '#2e7d32',
  bad: '#c62828',
  a: '#90a4ae',
  b: '#1565c0',
  oracle: '#ffb300',
  series: ['#1565c0', '#2e7d32', '#ef6c00', '#6a1b9a', '#00838f', '#ad1457', '#558b2f', '#4e342e', '#283593', '#9e9d24'],
};

export interface BarChart {
  name: string;                       // data-chart, for tests and links
  labels: string[];
  datasets: ChartDataset<'bar', (number | null)[]>[];
  horizontal?: boolean;
  stacked?: boolean;
  percent?: boolean;                  // values are shares 0..1, shown as %
  xTitle?: string;
  yTitle?: string;
  onClick?: (index: number) => void;
}

const charts: Chart[] = [];

// A bar chart in a fixed-height box whose height grows with the number of horizontal bars.
export function barChart(parent: HTMLElement, spec: BarChart): HTMLCanvasElement {
  const box = document.createElement('div');
  box.className = 'chart';
  box.dataset.chart = spec.name;
  if (spec.horizontal) box.style.height = `${Math.max(160, Math.min(2400, 40 + spec.labels.length * 22))}px`;
  const canvas = document.createElement('canvas');
  box.append(canvas);
  parent.append(box);
  const valueAxis = spec.horizontal ? 'x' : 'y';
  const categoryAxis = spec.horizontal ? 'y' : 'x';
  const format = (value: number | string) => (spec.percent ? `${Math.round(Number(value) * 1000) / 10}%` : `${value}`);
  const chart = new Chart(canvas, {
    type: 'bar',
    data: { labels: spec.labels, datasets: spec.datasets },
    options: {
      indexAxis: spec.horizontal ? 'y' : 'x',
      animation: false,
      responsive: true,
      maintainAspectRatio: false,
      scales: {
        [valueAxis]: {
          stacked: spec.stacked,
          beginAtZero: true,
          max: spec.percent && !spec.stacked ? 1 : undefined,
          // Counts are whole: no 0.2-command ticks.
          ticks: { callback: (value) => format(value), precision: spec.percent ? undefined : 0 },
          title: { display: !!(spec.horizontal ? spec.xTitle : spec.yTitle), text: (spec.horizontal ? spec.xTitle : spec.yTitle) ?? '' },
        },
        [categoryAxis]: {
          stacked: spec.stacked,
          ticks: { autoSkip: !spec.horizontal },
          title: { display: !!(spec.horizontal ? spec.yTitle : spec.xTitle), text: (spec.horizontal ? spec.yTitle : spec.xTitle) ?? '' },
        },
      },
      plugins: {
        legend: { display: spec.datasets.length > 1 },
        tooltip: { callbacks: { label: (item) => `${item.dataset.label ?? ''}: ${format(item.raw as number)}` } },
      },
      onClick: (_event, elements) => {
        if (spec.onClick && elements.length > 0) spec.onClick(elements[0].index);
      },
    },
  });
  charts.push(chart);
  return canvas;
}

export function chartCount(): number {
  return charts.length;
}
