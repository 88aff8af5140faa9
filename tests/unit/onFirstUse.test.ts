// Code loaded on first use: one load a page for every caller, and a failed load tried again by the next caller.
import { describe, expect, it, vi } from 'vitest';
import { onFirstUse } from '../../packages/shading-viewports/src/core/onFirstUse';

describe('onFirstUse', () => {
  it('loads once for every caller and keeps the module', async () => {
    const importer = vi.fn(async () => ({ answer: 42 }));
    const code = onFirstUse(importer);
    expect(code.loaded).toBeNull();
    const [a, b] = await Promise.all([code.load(), code.load()]);
    expect(a).toBe(b);
    expect(code.loaded).toBe(a);
    await code.load();
    expect(importer).toHaveBeenCalledTimes(1);
  });

  it('rejects a failed load and tries again on the next call', async () => {
    const importer = vi.fn().mockRejectedValueOnce(new Error('chunk 404')).mockResolvedValueOnce({ ok: true });
    const code = onFirstUse(importer as () => Promise<{ ok: boolean }>);
    await expect(code.load()).rejects.toThrow('chunk 404');
    expect(code.loaded).toBeNull();
    expect(await code.load()).toEqual({ ok: true });
    expect(importer).toHaveBeenCalledTimes(2);
  });
});
