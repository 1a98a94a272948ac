import { login } from '../api.js';
import { h } from '../dom.js';

export function mountLogin(el, { onLoggedIn }) {
  const password = h('input', { type: 'password', id: 'password', autocomplete: 'current-password', required: true });
  const error = h('p', { class: 'error', id: 'login-error', role: 'alert' });
  const button = h('button', { type: 'submit', id: 'login-button' }, 'Log in');
  const form = h(
    'form',
    { class: 'login', onsubmit: submit },
    h('h1', {}, 'fsae-operator'),
    h('label', { for: 'password' }, 'Password'),
    password,
    button,
    error,
  );

  async function submit(e) {
    e.preventDefault();
    error.textContent = '';
    button.disabled = true;
    try {
      await login(password.value);
      onLoggedIn();
    } catch (err) {
      // 401 wrong password, 429 rate-limited with the wait; both as the operator said them.
      error.textContent = err.message;
    } finally {
      button.disabled = false;
    }
  }

  el.append(form);
  password.focus();
  return () => form.remove();
}
