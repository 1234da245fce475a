// @vitest-environment happy-dom
// The side panels' tabs in a DOM without a browser (happy-dom): panels built on first show,
// taken down by reset() and built anew when shown again — what lets e2e tests share a page.
import { describe, expect, it } from 'vitest';
import { mountTabs } from '../../../src/ui/tabs';

const SPECS = [
  { id: 'lesson', label: 'Lesson' },
  { id: 'keys', label: 'Keyframes' },
  { id: 'check', label: 'Check' },
];

function setUp() {
  document.body.replaceChildren();
  const side = document.createElement('div');
  document.body.append(side);
  return mountTabs(side, SPECS, 'Panels');
}

describe('tabs', () => {
  it('build a panel when it is first shown, once', () => {
    const tabs = setUp();
    let built = 0;
    tabs.whenShown('keys', (panel) => {
      built++;
      panel.append(document.createElement('p'));
    });
    expect(built).toBe(0);
    tabs.select('keys');
    tabs.select('lesson');
    tabs.select('keys');
    expect(built).toBe(1);
    expect(tabs.panels.keys!.childElementCount).toBe(1);
  });

  it('reset: the first tab, and a panel whose mount returned an unmount is taken down and built anew when shown', () => {
    const tabs = setUp();
    const log: string[] = [];
    tabs.whenShown('keys', (panel) => {
      log.push('mount');
      const p = document.createElement('p');
      panel.append(p);
      return () => {
        log.push('unmount');
        p.remove();
      };
    });
    tabs.select('keys');
    expect(document.getElementById('tab-keys')!.getAttribute('aria-selected')).toBe('true');
    tabs.reset();
    expect(log).toEqual(['mount', 'unmount']);
    expect(tabs.panels.keys!.childElementCount).toBe(0);
    expect(document.getElementById('tab-lesson')!.getAttribute('aria-selected')).toBe('true');
    expect(tabs.panels.keys!.hidden).toBe(true);
    tabs.select('keys');
    expect(log).toEqual(['mount', 'unmount', 'mount']);
    expect(tabs.panels.keys!.childElementCount).toBe(1);
  });

  it('reset leaves a panel that was never shown waiting, and one without an unmount as it is', () => {
    const tabs = setUp();
    const log: string[] = [];
    tabs.whenShown('keys', () => void log.push('keys'));
    tabs.whenShown('check', (panel) => {
      log.push('check');
      panel.append(document.createElement('p'));
    });
    tabs.select('check');
    tabs.reset();
    expect(tabs.panels.check!.childElementCount).toBe(1);
    tabs.select('check');
    tabs.select('keys');
    expect(log).toEqual(['check', 'keys']);
  });

  it('a panel on show at registration is built at once', () => {
    const tabs = setUp();
    let built = false;
    tabs.whenShown('lesson', () => void (built = true));
    expect(built).toBe(true);
  });
});
