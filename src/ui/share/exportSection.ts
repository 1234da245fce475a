// Export: the scene as playable VRML97 / X3D worlds (src/exchange/worldExport.ts), as a glTF
// binary (loaded on demand), and a PNG of the views.
import { t } from '../../i18n';
import { button, el, setText } from '../../dom/el';
import { exportWorld, WORLD_FILES, type WorldFormat } from '../../exchange/worldExport';
import type { Commands } from '../../model/commands';
import type { Store } from '../../model/store';
import { cssColor } from '../../theme';
import { download, section } from './section';

export class ExportSection {
  readonly element = section(t('share.export'), 'share-export-title');
  private readonly note = el('p', 'field-notice share-export-note');
  private readonly out = el('textarea', 'share-text');

  constructor(
    private readonly store: Store,
    private readonly commands: Commands,
    /** Asks the 3D views to draw now (for the PNG); absent without WebGL. */
    private readonly requestRender?: () => void,
  ) {
    const help = el(
      'p',
      'share-help',
      t('share.exportHelp'),
    );
    const row = el('div', 'share-row');
    const worlds = (Object.keys(WORLD_FILES) as WorldFormat[]).map((format) =>
      button(t('share.exportFormat', { format: WORLD_FILES[format].label, extension: WORLD_FILES[format].name.replace(/^.*\./, '.') }), () => this.exportText(format)),
    );
    const glb = button(t('share.exportFormat', { format: 'glTF', extension: '.glb' }));
    glb.addEventListener('click', () => void this.exportGlb(glb));
    row.append(...worlds, glb, button(t('share.savePng'), () => this.savePng()));
    this.note.setAttribute('aria-live', 'polite');
    const label = el('label', 'share-label', t('share.exportedText'));
    this.out.id = 'share-export-text';
    this.out.rows = 7;
    this.out.readOnly = true;
    this.out.spellcheck = false;
    label.htmlFor = this.out.id;
    this.element.append(help, row, this.note, label, this.out);
  }

  private exportText(format: WorldFormat): void {
    const { text, summary } = exportWorld(this.store.get().scene, format);
    this.out.value = text;
    download(WORLD_FILES[format].name, WORLD_FILES[format].mime, text);
    setText(this.note, summary);
    this.commands.notify(summary);
  }

  private async exportGlb(glb: HTMLButtonElement): Promise<void> {
    glb.disabled = true;
    try {
      const { exportGlb } = await import('../../exchange/gltfExport');
      const { data, summary } = await exportGlb(this.store.get().scene);
      download('gimbal-lab.glb', 'model/gltf-binary', data);
      setText(this.note, summary);
      this.commands.notify(summary);
    } catch (error) {
      this.commands.notify(t('share.glbFailed', { error: error instanceof Error ? error.message : String(error) }));
    } finally {
      glb.disabled = false;
    }
  }

  private savePng(): void {
    this.requestRender?.();
    // After the render host's frame in this same animation frame, while its drawing buffer is intact.
    requestAnimationFrame(() => {
      try {
        const a = document.createElement('a');
        a.href = viewsPng();
        a.download = 'gimbal-lab-views.png';
        a.hidden = true;
        document.body.append(a);
        a.click();
        a.remove();
        this.commands.notify(t('share.pngSaved'));
      } catch (error) {
        this.commands.notify(t('share.pngFailed', { error: error instanceof Error ? error.message : String(error) }));
      }
    });
  }
}

/** The views region as one image: the WebGL canvas, every other canvas (plots), the titles. */
function viewsPng(): string {
  const views = document.getElementById('views');
  if (!views) throw new Error('the views are not on the page');
  const box = views.getBoundingClientRect();
  const scale = window.devicePixelRatio || 1;
  const out = document.createElement('canvas');
  out.width = Math.max(1, Math.round(box.width * scale));
  out.height = Math.max(1, Math.round(box.height * scale));
  const g = out.getContext('2d');
  if (!g) throw new Error('no 2D canvas available');
  g.scale(scale, scale);
  g.fillStyle = getComputedStyle(document.documentElement).getPropertyValue('--bg').trim() || cssColor('dark', 'bg');
  g.fillRect(0, 0, box.width, box.height);
  for (const view of views.querySelectorAll<HTMLElement>('.view')) {
    const r = view.getBoundingClientRect();
    if (r.width < 2 || r.height < 2) continue;
    g.fillStyle = getComputedStyle(view).backgroundColor;
    g.fillRect(r.left - box.left, r.top - box.top, r.width, r.height);
  }
  for (const canvas of views.querySelectorAll('canvas')) {
    const r = canvas.getBoundingClientRect();
    if (r.width < 2 || r.height < 2) continue;
    g.drawImage(canvas, r.left - box.left, r.top - box.top, r.width, r.height);
  }
  g.fillStyle = getComputedStyle(document.documentElement).getPropertyValue('--text').trim() || cssColor('dark', 'text');
  g.font = `600 ${Math.round(15 * (parseFloat(getComputedStyle(document.documentElement).fontSize) / 15))}px system-ui, sans-serif`;
  g.textBaseline = 'top';
  for (const title of views.querySelectorAll<HTMLElement>('.view-title')) {
    const r = title.getBoundingClientRect();
    if (r.width < 1) continue;
    g.fillText(title.textContent ?? '', r.left - box.left, r.top - box.top);
  }
  return out.toDataURL('image/png');
}
