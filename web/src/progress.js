// The line under the picture: what the renderer is doing, samples done of
// the scene's total and the time, or why the picture is not of the text.

/** Seconds with one decimal. */
const seconds = (ms) => `${(ms / 1000).toFixed(1)} s`;

/**
 * The status line for the renderer's `progress` and the checker's `report`
 * (either may be null); a render in path mode says so.
 */
export function formatProgress(progress, report) {
  if (report && !report.ok) {
    const errors = report.diagnostics.filter((d) => d.severity === 'error').length + report.omitted;
    const noun = errors === 1 ? 'error' : 'errors';
    return `The scene has ${errors} ${noun} (marked in the editor); the picture is the last good one.`;
  }
  if (!progress) return report ? 'Starting…' : 'Reading the scene…';
  const samples = `${progress.samplesDone}/${progress.samples} samples${progress.mode === 'path' ? ' (path mode)' : ''}`;
  switch (progress.state) {
    case 'rendering':
      return progress.samplesDone === 0 && progress.previewOnly
        ? `Preview · ${seconds(progress.elapsed)}`
        : `Rendering: ${samples} · ${seconds(progress.elapsed)}`;
    case 'done':
      return progress.previewOnly ? 'Preview (release the mouse to render)' : `Done: ${samples} in ${seconds(progress.elapsed)}`;
    case 'stopped':
      return `Stopped at ${samples} after ${seconds(progress.elapsed)}.`;
    default:
      return `The renderer failed: ${progress.error}`;
  }
}
