/**
 * A banner over the top of the page saying the car model asked for (`?car=`) did not load and the
 * built-in car drives instead: the message names the file and the failure. Unlike the error overlay
 * the race goes on under it; its button closes it.
 */
export function showCarWarning(document: Document, message: string): HTMLElement {
  document.getElementById('nvmc-car-error')?.remove();
  const banner = document.createElement('div');
  banner.id = 'nvmc-car-error';
  banner.setAttribute('role', 'alert');
  const title = document.createElement('strong');
  title.textContent = 'The car model could not be loaded: the built-in car drives instead.';
  const detail = document.createElement('pre');
  detail.textContent = message;
  const close = document.createElement('button');
  close.type = 'button';
  close.textContent = 'Close';
  close.addEventListener('click', () => banner.remove());
  banner.append(title, detail, close);
  document.body.append(banner);
  return banner;
}
