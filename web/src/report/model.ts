// The report's data, as errand's report writer (src/report/) puts it into the page. Every field
// may be missing in a report of another errand version: the page draws what is there.
export interface Totals { total: number; ok: number; rate: number }
export interface TypeRow {
  type: string; ok: number; total: number; rate: number;
  p50?: number | null; p95?: number | null; oracle_p50?: number | null; oracle_p95?: number | null;
}
export interface Failure {
  id: string; type?: string; text?: string; reason?: string; cause?: string; class: string;
  sim_time?: number | null; oracle_time?: number | null; frames_done?: number | null; frames_total?: number | null;
  judged_from?: string | null; checks?: unknown; parse?: unknown; expected?: unknown; plan?: unknown; events?: unknown;
  voice?: string; noise_db?: number | null; heard?: string; heard_by?: string; ask_back?: string;
  words?: [string, number][]; shapes_misfit?: number | null;
}
export interface Reason { reason: string; count: number; failures: number[] }
export interface VoiceRow {
  voice: string; noise_db: number | null; commands: number | null; frame_accuracy: number | null;
  word_error_rate: number | null; empty_results: number | null; ask_backs: number | null;
  acted_on_wrong_frames: number | null; real_time_factor: number | null;
  heard_by_language_model?: number | null; to_refuse?: number | null; refused_or_asked?: number | null;
  to_serve?: number | null; served_accuracy?: number | null;
}
export interface GpsrTest { test: number | string; score: number | null; items: Record<string, number>; lost?: string[]; commands: unknown; order?: string | null; interleaved?: boolean | null; sim_time: number | null }
export interface LostPoints { item: string; points: number; tests: number }
export interface Scores { tests: number; mean: number | null; p10: number | null; worst: number | null; best: number | null; max_possible: number | null }
export interface RunModel {
  kind: string; source: string; notes: string[];
  totals?: Totals; run?: Record<string, unknown> | null; corpus?: string;
  types?: TypeRow[]; has_oracle?: boolean; failures?: Failure[]; reasons?: Reason[];
  voices?: VoiceRow[]; tests?: GpsrTest[]; item_names?: string[]; scores?: Scores; points_lost?: LostPoints[];
}
export interface Side { source: string; totals: Totals | null; notes: string[]; run: Record<string, unknown> | null }
export interface CompareItem { id: string; type?: string; text?: string; ok?: boolean; reason?: string; class?: string; score?: number | null }
export interface CompareRow { id: string; type?: string; text?: string; a: CompareItem | null; b: CompareItem | null; change?: number }
export interface CompareModel {
  kind: 'compare'; of: string; a: Side; b: Side; notes: string[];
  types: { type: string; a: TypeRow | null; b: TypeRow | null }[];
  better: CompareRow[]; worse: CompareRow[]; changed: CompareRow[]; only_a: CompareItem[]; only_b: CompareItem[]; shared: number;
  voices?: { a: VoiceRow[]; b: VoiceRow[] }; scores?: { a: Scores; b: Scores };
}
export type Model = RunModel | CompareModel;
