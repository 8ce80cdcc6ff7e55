// The lab's markup, the one copy of it: every page that shows a lab (the
// page, an embed, the demo, a host using mountLab) gets it from here. It is
// static text owned by this module, parsed once; nothing from a URL or a
// message is ever put into it as HTML. Parts the code fills carry data-part;
// ids exist only for label and ARIA links, and every lab prefixes its own, so
// two labs on one page never share one. The panels are headed but are not
// landmarks: two labs on a page would repeat every landmark's name, and the
// host page decides the landmarks (the lab's page puts it in <main>). Its Ĵ
// and B̂ are given hats that every engine draws (hats.js).
import { drawHats } from './hats.js';

const LAB = `
<div class="accel-lab">
  <div class="lab">
    <div class="panel presets" data-part="presets-panel">
      <h2 class="group-title" id="presets-title">Presets</h2>
      <div class="preset-list" data-part="presets" role="group" aria-labelledby="presets-title"></div>
    </div>

    <div class="panel controls" data-part="controls-panel">
      <h2 class="visually-hidden">Controls</h2>
      <details class="keyboard-help">
        <summary>Keyboard help</summary>
        <dl>
          <div><dt><kbd>Tab</kbd>, <kbd>Shift</kbd>+<kbd>Tab</kbd></dt><dd>next, previous control</dd></div>
          <div><dt><kbd>←</kbd> <kbd>→</kbd> or <kbd>↓</kbd> <kbd>↑</kbd></dt><dd>a slider one step (0.01; 0.05 for v, a<sub>des</sub> and the positions)</dd></div>
          <div><dt><kbd>Shift</kbd>+arrow</dt><dd>a tenth of a step</dd></div>
          <div><dt><kbd>Page Up</kbd>, <kbd>Page Down</kbd></dt><dd>ten steps</dd></div>
          <div><dt><kbd>Home</kbd>, <kbd>End</kbd></dt><dd>the slider’s ends</dd></div>
          <div><dt>Number box</dt><dd>type any value; <kbd>↓</kbd> <kbd>↑</kbd> one step</dd></div>
          <div><dt>Named positions</dt><dd>arrows pick one</dd></div>
          <div><dt>Certified</dt><dd><kbd>Space</kbd> switches it on or off</dd></div>
          <div><dt><kbd>Enter</kbd>, <kbd>Space</kbd></dt><dd>press a button</dd></div>
        </dl>
        <p>After a change, a screen reader hears the new acceleration range once the input pauses.</p>
      </details>

      <fieldset class="group" data-group="rounding">
        <legend class="group-title">Rounding</legend>
        <label class="switch" data-part="certified">
          <input type="checkbox" role="switch" id="certified-switch" aria-describedby="certified-hint">
          <span>Certified</span>
        </label>
        <p class="hint" id="certified-hint">Exact digits marked ✓; any other value an interval rounded outward, so it contains the exact value.</p>
      </fieldset>

      <fieldset class="group" data-group="box">
        <legend class="group-title">Nominal model and its box</legend>
        <div class="control-list" data-part="box-controls"></div>
      </fieldset>

      <fieldset class="group" data-group="command">
        <legend class="group-title">State and command</legend>
        <div class="control-list" data-part="command-controls"></div>
        <div class="sweep" data-group="sweep">
          <label class="menu" data-part="sweep"><span>The plot sweeps</span>
            <select id="sweep-menu">
              <option value="aDes">the request a_des</option>
              <option value="v">the velocity v</option>
            </select>
          </label>
          <p class="sweep-title">a<sub>des</sub> over</p>
          <div class="control-list sweep-list" data-part="sweep-controls"></div>
          <p class="sweep-title">v over</p>
          <div class="control-list sweep-list" data-part="v-sweep-controls"></div>
        </div>
      </fieldset>

      <details class="group beyond" data-group="beyond" data-part="beyond">
        <summary class="group-title">Beyond the box</summary>
        <p class="hint" data-part="beyond-hint">What the lesson’s box leaves out: Coulomb friction with sticking, an error in the measured speed, and ranges entered in any form.</p>
        <div class="control-list" data-part="friction-controls"></div>
        <label class="menu" data-part="vFrame"><span>v is</span>
          <select id="vFrame-menu">
            <option value="v">the true speed, read as v ± E</option>
            <option value="measured">the measured speed; true in v ± E</option>
          </select>
        </label>
        <div class="control-list" data-part="error-controls"></div>
        <label class="menu" data-part="jForm"><span>J’s range as</span>
          <select id="jForm-menu">
            <option value="pm">± r_J</option>
            <option value="range">[J_min, J_max]</option>
            <option value="pct">± p_J % of the nominal</option>
          </select>
        </label>
        <div class="control-list" data-part="j-form-controls"></div>
        <label class="menu" data-part="bForm"><span>B’s range as</span>
          <select id="bForm-menu">
            <option value="pm">± r_B</option>
            <option value="range">[B_min, B_max]</option>
            <option value="pct">± p_B % of the nominal</option>
          </select>
        </label>
        <div class="control-list" data-part="b-form-controls"></div>
        <label class="menu" data-part="dForm"><span>d’s range as</span>
          <select id="dForm-menu">
            <option value="pm">± D</option>
            <option value="range">[d_min, d_max]: D is then d_max</option>
          </select>
        </label>
        <div class="control-list" data-part="d-form-controls"></div>
      </details>

      <fieldset class="group" data-group="position">
        <legend class="group-title">Selected actual model</legend>
        <p class="hint">A fixed relative position in the box: −1 is the lower end of a range, +1 the upper end. Change a half-width and the selected joint moves with the box.</p>
        <div class="position-list" data-part="positions" role="radiogroup" aria-label="Named positions in the box"></div>
        <div class="control-list" data-part="position-controls"></div>
        <p class="hint" data-part="actual-hint">Or type J, B or d to choose any model, even one outside the box; an empty box follows its position, and a named position clears them.</p>
        <div class="control-list" data-part="actual-controls"></div>
      </fieldset>

      <fieldset class="group" data-group="samples">
        <legend class="group-title">Sample models</legend>
        <p class="hint">Random models from the box, drawn under the band by the core’s seeded generator (SplitMix64): a seed gives the same models everywhere. 0 models is off.</p>
        <div class="control-list" data-part="sample-controls"></div>
        <div class="sample-choices">
          <label class="menu" data-part="sampleDist"><span>Distribution</span>
            <select id="sampleDist-menu">
              <option value="uniform">uniform in the box</option>
              <option value="corners">only the box’s corners</option>
              <option value="normal">normal, half-width = 2σ</option>
            </select>
          </label>
          <button type="button" class="more-samples" data-part="more-samples" data-action="add-samples">Add 100 more</button>
        </div>
      </fieldset>

      <button type="button" class="reset" data-part="reset">Reset everything</button>
    </div>

    <div class="panel figure">
      <h2 class="visually-hidden">The acceleration band over the requested acceleration</h2>
      <div class="lab-tools" data-part="tools" role="group"></div>
      <div class="waiting" data-part="waiting" hidden>
        <p data-part="waiting-text"></p>
        <button type="button" class="reveal" data-part="reveal" data-action="reveal">Reveal</button>
      </div>
      <ul class="legend" data-part="legend">
        <li data-shows="band"><svg class="swatch" viewBox="0 0 28 14" aria-hidden="true"><rect class="swatch-band" x="0.75" y="2" width="26.5" height="10"/></svg><span>allowed band [a<sub>min</sub>, a<sub>max</sub>]</span></li>
        <li><svg class="swatch" viewBox="0 0 28 14" aria-hidden="true"><line class="swatch-nominal" x1="0" y1="7" x2="28" y2="7"/></svg><span>nominal prediction a = a<sub>des</sub></span></li>
        <li data-shows="selected"><svg class="swatch" viewBox="0 0 28 14" aria-hidden="true"><line class="swatch-selected" x1="0" y1="7" x2="28" y2="7"/><path class="swatch-selected-point" d="M14 2.5 L18.5 7 L14 11.5 L9.5 7 Z"/></svg><span>selected actual model</span></li>
        <li data-part="sample-legend" hidden><svg class="swatch" viewBox="0 0 28 14" aria-hidden="true"><line class="swatch-sampled" x1="0" y1="10" x2="28" y2="3"/><line class="swatch-sampled" x1="0" y1="5" x2="28" y2="11"/></svg><span>sampled models (not a bound)</span></li>
        <li data-part="gap-legend" hidden><svg class="swatch" viewBox="0 0 28 14" aria-hidden="true"><rect class="swatch-band" x="0.75" y="1" width="26.5" height="4"/><rect class="swatch-band" x="0.75" y="9" width="26.5" height="4"/><line class="swatch-hull" x1="0" y1="7" x2="28" y2="7"/></svg><span>a gap between pieces: no model in the box gives it; the dashed hull would claim it</span></li>
        <li data-part="pin-legend" hidden><svg class="swatch" viewBox="0 0 28 14" aria-hidden="true"><line class="swatch-pinned" x1="0" y1="3" x2="28" y2="3"/><line class="swatch-pinned" x1="0" y1="11" x2="28" y2="11"/></svg><span>pinned band, numbered</span></li>
        <li data-shows="band"><svg class="swatch" viewBox="0 0 28 14" aria-hidden="true"><circle class="swatch-marker" cx="14" cy="7" r="4.5"/></svg><span>band ends at the current a<sub>des</sub></span></li>
      </ul>
      <div class="plot-frame">
        <canvas data-part="plot" role="img" aria-label="Plot of the acceleration band over the requested acceleration" aria-describedby="plot-caption plot-description" aria-details="plot-data"></canvas>
        <p id="plot-empty" class="plot-empty" data-part="plot-empty" hidden>No band: an input breaks a rule of the model (see its message).</p>
      </div>
      <p id="plot-caption" class="plot-caption" data-part="plot-caption" tabindex="-1"></p>
      <p class="readout-strip" data-part="readout-strip" aria-hidden="true" hidden></p>
      <p id="plot-description" class="visually-hidden" data-part="plot-description"></p>
      <p class="visually-hidden" data-part="announcer" role="status"></p>
      <p class="note is-error" data-part="global-error" role="alert" hidden></p>
    </div>

    <div class="figure-tools" data-part="figure-tools">
      <div class="actions" data-part="actions" role="group" aria-label="Share and export">
        <button type="button" data-part="copy-link">Copy link</button>
        <button type="button" data-part="share" data-action="share" aria-haspopup="dialog">Share and embed…</button>
        <button type="button" data-part="download-png">Download PNG</button>
        <button type="button" data-part="download-csv">Download CSV</button>
        <p class="actions-status" data-part="actions-status" role="status"></p>
        <input class="link-field" data-part="link-field" type="text" readonly aria-label="Link to this setup" hidden>
      </div>
      <div class="pins" data-part="pins" role="group" aria-label="Pinned bands">
        <button type="button" data-part="pin" data-action="pin">Pin this band</button>
        <button type="button" data-part="clear-pins" data-action="clear-pins">Clear pins</button>
        <label class="switch" data-part="yLock">
          <input type="checkbox" role="switch" id="yLock-switch">
          <span>Hold the y-axis to the pins</span>
        </label>
      </div>
    </div>

    <div class="panel readouts" data-part="readouts">
      <h2 class="panel-title">At the current request a<sub>des</sub></h2>
      <p class="hint" data-part="readouts-waiting" hidden>Hidden until you reveal them.</p>
      <div class="readout-group" data-shows="readouts">
        <dl class="readout-list">
          <div class="readout"><dt>Command torque τ = Ĵ a<sub>des</sub> + B̂ v</dt><dd data-readout="torque"></dd></div>
          <div class="readout"><dt>Numerator range [N<sub>min</sub>, N<sub>max</sub>]</dt><dd data-readout="numerator"></dd></div>
          <div class="readout is-key"><dt>Acceleration range [a<sub>min</sub>, a<sub>max</sub>]</dt><dd data-readout="acceleration"></dd></div>
          <div class="readout"><dt>Worst absolute error</dt><dd data-readout="worst-error"></dd></div>
          <div class="readout is-key" data-part="pieces-readout" hidden><dt>Pieces of the set</dt><dd data-readout="pieces"></dd></div>
        </dl>
        <p class="note disconnected-note" data-part="disconnected-note" hidden></p>
        <p class="note certified-note" data-part="certified-note" role="status" hidden></p>
      </div>

      <div class="readout-group samples-group" data-part="sample-readouts" hidden>
        <h3 class="readout-subtitle" data-part="sample-title">Sampled models</h3>
        <dl class="readout-list">
          <div class="readout is-sampled"><dt>Sampled range at a<sub>des</sub></dt><dd data-readout="sampled-range"></dd></div>
          <div class="readout"><dt>Share of the band’s width covered</dt><dd data-readout="sample-coverage"></dd></div>
        </dl>
        <p class="sample-note" data-part="sample-note"></p>
      </div>

      <div class="readout-group pins-group" data-part="pin-readouts" hidden>
        <h3 class="readout-subtitle">Pinned bands at the current state</h3>
        <ol class="pin-list" data-part="pin-list"></ol>
      </div>

      <div class="readout-group" data-shows="selected">
        <h3 class="readout-subtitle">Selected actual model</h3>
        <dl class="readout-list">
          <div class="readout"><dt>Inertia J</dt><dd data-readout="selected-j"></dd></div>
          <div class="readout"><dt>Damping B</dt><dd data-readout="selected-b"></dd></div>
          <div class="readout"><dt>Disturbance d</dt><dd data-readout="selected-d"></dd></div>
          <div class="readout is-selected"><dt>Its acceleration a</dt><dd data-readout="selected-acceleration"></dd></div>
          <div class="readout"><dt>Its error a − a<sub>des</sub></dt><dd data-readout="selected-error"></dd></div>
          <div class="readout is-verdict"><dt>In the box?</dt><dd data-readout="selected-inside"></dd></div>
        </dl>
        <p class="outside-note" data-part="outside-note" hidden>Such a model violates the assumptions of the bound, so its acceleration does not contradict the band: the band covers only the joints the box allows.</p>
      </div>

      <div class="readout-group candidates-group" data-shows="candidates">
        <h3 class="readout-subtitle">The four candidates N/J (rad/s²)</h3>
        <table class="candidates">
          <thead>
            <tr>
              <td></td>
              <th scope="col">J<sub>min</sub> = <span data-box-end="inertia-min"></span></th>
              <th scope="col">J<sub>max</sub> = <span data-box-end="inertia-max"></span></th>
            </tr>
          </thead>
          <tbody>
            <tr>
              <th scope="row">N<sub>min</sub></th>
              <td data-candidate="min-min"></td>
              <td data-candidate="min-max"></td>
            </tr>
            <tr>
              <th scope="row">N<sub>max</sub></th>
              <td data-candidate="max-min"></td>
              <td data-candidate="max-max"></td>
            </tr>
          </tbody>
        </table>
        <p class="extremes" data-readout="extremes"></p>
      </div>
      <div class="plot-data" data-part="plot-data">
        <button type="button" class="data-toggle" data-part="data-toggle" aria-controls="plot-data">Show data</button>
        <div id="plot-data" class="table-scroll visually-hidden" data-part="data-table" role="group" aria-labelledby="plot-data-caption">
          <table>
            <caption id="plot-data-caption">The plotted values, in rad/s², at each requested a<sub>des</sub>: <span data-part="data-band"></span></caption>
            <thead>
              <tr></tr>
            </thead>
            <tbody></tbody>
          </table>
        </div>
      </div>
    </div>

    <div class="panel lesson" data-part="lesson">
      <h2 class="panel-title">What the band means</h2>
      <p>A rigid joint turns in a horizontal plane: J a = τ − B v + d, with J &gt; 0 and B ≥ 0. The command uses the nominal model, τ = Ĵ a<sub>des</sub> + B̂ v, so it predicts a = a<sub>des</sub>.</p>
      <p>The box allows every combination of J in [Ĵ − r<sub>J</sub>, Ĵ + r<sub>J</sub>], B in [B̂ − r<sub>B</sub>, B̂ + r<sub>B</sub>] and d in [−D, D]. The speed v and the torque τ are exact; there is no sensor noise, clipping or motor dynamics.</p>
      <p>The band is the smallest interval holding every acceleration the box allows, at one instant. It is a deterministic range: it carries no probability or confidence level, and says nothing about a joint outside the box.</p>
      <h3 class="readout-subtitle">Try</h3>
      <ul class="try">
        <li>Negative acceleration: which inertia end gives the most negative a?</li>
        <li>Zero acceleration command: the nominal model predicts 0, yet both signs are possible.</li>
        <li>Inertia uncertainty only, then set a<sub>des</sub> = 0: the interval collapses.</li>
        <li>Exact nominal model: the band collapses onto the lines.</li>
      </ul>
    </div>
  </div>
</div>`;

// One quantity's control; controls.js fills it and links its ids.
const CONTROL = `
<div class="control">
  <div class="control-head">
    <label class="control-label"><span class="symbol"><span class="symbol-base"></span><sub></sub></span> <span class="control-name"></span></label>
  </div>
  <div class="control-inputs">
    <input type="range">
    <input class="number-box" type="number" inputmode="decimal">
    <span class="unit"></span>
  </div>
  <p class="control-message" role="alert"></p>
</div>`;

const REFERENCE_ATTRIBUTES = ['for', 'aria-labelledby', 'aria-describedby', 'aria-controls', 'aria-details'];

let parsed = null;
function templates() {
  parsed ??= Object.fromEntries(Object.entries({ lab: LAB, control: CONTROL }).map(([name, html]) => {
    const template = document.createElement('template');
    template.innerHTML = html.trim();
    drawHats(template.content);
    return [name, template.content.firstElementChild];
  }));
  return parsed;
}

// Rewrites every id in root, and every attribute naming one, through idFor.
function prefixIds(root, idFor) {
  for (const element of root.querySelectorAll('[id]')) element.id = idFor(element.id);
  for (const name of REFERENCE_ATTRIBUTES) {
    for (const element of root.querySelectorAll(`[${name}]`)) {
      element.setAttribute(name, element.getAttribute(name).split(/\s+/).map(idFor).join(' '));
    }
  }
}

// A fresh copy of the lab's markup with its ids made by idFor.
export function createLabMarkup(idFor) {
  const root = templates().lab.cloneNode(true);
  prefixIds(root, idFor);
  return root;
}

// A fresh, empty control for controls.js.
export const createControlMarkup = () => templates().control.cloneNode(true);
