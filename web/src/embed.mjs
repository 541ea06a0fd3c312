// web/embed.html: the <hrt-player> element on a page of its own. Marks the element when it has
// loaded and counts its events, for the browser tests.
import './hrt-player-element.mjs';

const player = document.querySelector('hrt-player');
player.dataset.events = '0';
player.addEventListener('load', () => { player.dataset.loaded = 'yes'; });
player.addEventListener('hrtevent', () => { player.dataset.events = String(Number(player.dataset.events) + 1); });
