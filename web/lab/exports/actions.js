// The lab's actions: copy a link to this setup, download the figure (PNG) and
// the band (CSV). Each acts on the state and result on screen, so a file
// always shows what the student sees; the downloads are off while there is
// no band to export.
import { translate } from '../state/i18n.js';
import { caseFileStem } from '../views/case-text.js';
import { sweepCsv } from './csv.js';

// A blob: link clicked from inside the lab, so it works from file:// and
// under the page's Content-Security-Policy; the URL is freed once the
// download has had time to start.
function download(container, blob, fileName) {
  const url = URL.createObjectURL(blob);
  const anchor = document.createElement('a');
  anchor.href = url;
  anchor.download = fileName;
  anchor.hidden = true;
  container.append(anchor);
  anchor.click();
  anchor.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}

// parts: the buttons, the status line and the link field; lab: link() and
// latest() = { state, result }.
export function createActions(parts, lab) {
  const { copyLink, downloadPng, downloadCsv, status, linkField, container } = parts;
  // A status in the lab's language now.
  const say = (key) => { status.textContent = translate(lab.latest()?.state.lang ?? 'en', key); };

  copyLink.addEventListener('click', async () => {
    const link = lab.link();
    linkField.value = link;
    try {
      await navigator.clipboard.writeText(link);
      linkField.hidden = true;
      say('status.linkCopied');
    } catch {
      // No clipboard (an iframe without allow="clipboard-write", an old
      // browser): the link is shown selected, to copy by hand.
      linkField.hidden = false;
      linkField.focus();
      linkField.select();
      say('status.copySelected');
    }
  });

  downloadPng.addEventListener('click', async () => {
    const { state, result } = lab.latest();
    // Loaded at the first export: the figure's code and Chart.js's legend and
    // title are no part of the page's load.
    const { figurePng } = await import('./figure-png.js');
    download(container, await figurePng(container, result, state), `${caseFileStem(state)}.png`);
    say('status.figure');
  });

  downloadCsv.addEventListener('click', () => {
    const { state, result } = lab.latest();
    const csv = new Blob([sweepCsv(result, state, lab.link())], { type: 'text/csv;charset=utf-8' });
    download(container, csv, `${caseFileStem(state)}.csv`);
    say('status.data');
  });

  return {
    render({ sweep }) {
      downloadPng.disabled = !sweep;
      downloadCsv.disabled = !sweep;
    },
  };
}
