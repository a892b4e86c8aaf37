// flexwing's page script (Jupyter Book includes every JS file of _static).
// A table of class flexwing-cards is a stack of cards on a phone (flexwing.css); each cell
// gets its column's name as data-label, which the card prints before the cell's value.
document.addEventListener("DOMContentLoaded", () => {
  for (const table of document.querySelectorAll("table.flexwing-cards")) {
    const heads = Array.from(table.querySelectorAll("thead th")).map(
      (th) => th.textContent.trim());
    for (const tr of table.querySelectorAll("tbody tr")) {
      Array.from(tr.children).forEach((td, i) => {
        if (heads[i]) td.setAttribute("data-label", heads[i]);
      });
    }
  }
});
