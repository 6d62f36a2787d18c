/* eaoa map page: draws the plan's JSON (#eaoa-map-data) with Leaflet. No network use except
   the optional basemap tiles, added only while the browser is online. */
(function () {
  "use strict";
  var data = JSON.parse(document.getElementById("eaoa-map-data").textContent);
  var geo = data.crs === "geographic";

  var map = L.map("map", {
    crs: geo ? L.CRS.EPSG3857 : L.CRS.Simple,
    minZoom: geo ? 2 : -8,
    maxZoom: geo ? 22 : 8,
    zoomSnap: 0.25,
    attributionControl: true
  });
  map.attributionControl.setPrefix(
    '<a href="https://leafletjs.com" title="A JavaScript library for interactive maps">Leaflet</a>');

  // ------------------------------------------------------------------ basemaps (geographic only)
  var bases = {};
  var baseControl = {};
  var noBase = L.layerGroup();
  var chosenByUser = false;
  if (geo) {
    bases.osm = L.tileLayer("https://tile.openstreetmap.org/{z}/{x}/{y}.png", {
      maxNativeZoom: 19, maxZoom: 22, className: "eaoa-tiles-osm",
      attribution: '&copy; <a href="https://www.openstreetmap.org/copyright">OpenStreetMap</a> contributors'
    });
    bases.imagery = L.tileLayer(
      "https://server.arcgisonline.com/ArcGIS/rest/services/World_Imagery/MapServer/tile/{z}/{y}/{x}", {
        maxNativeZoom: 19, maxZoom: 22, className: "eaoa-tiles-imagery",
        attribution: "Imagery &copy; Esri, Maxar, Earthstar Geographics, and the GIS User Community"
      });
    baseControl["No basemap"] = noBase;
    baseControl["OpenStreetMap"] = bases.osm;
    baseControl["Esri World Imagery"] = bases.imagery;
  }
  var baseNote = document.createElement("span");

  function setBase(layer) {
    [noBase, bases.osm, bases.imagery].forEach(function (l) {
      if (l && l !== layer && map.hasLayer(l)) { map.removeLayer(l); }
    });
    if (layer && !map.hasLayer(layer)) { layer.addTo(map); }
  }

  // ------------------------------------------------------------------ the plan
  function pathStyle(m, extra) {
    var s = { color: m.colour, weight: 3, opacity: 0.9, dashArray: m.dash || null };
    for (var k in extra) { s[k] = extra[k]; }
    return s;
  }

  var overlays = {};
  var area = L.layerGroup();
  data.area.forEach(function (rings) {
    L.polygon(rings, { color: "#2b5d34", weight: 2, fillColor: "#7fbf7b", fillOpacity: 0.12,
      className: "eaoa-area" }).bindTooltip("Survey area").addTo(area);
  });
  var zones = L.layerGroup();
  data.zones.forEach(function (z, i) {
    L.polygon(z.rings, { color: "#b2182b", weight: 2, dashArray: "6 4", fillColor: "#ef8a62",
      fillOpacity: 0.35, className: "eaoa-zone" }).bindTooltip("No-fly zone " + (i + 1)).addTo(zones);
  });
  var obstacles = L.layerGroup();
  data.obstacles.forEach(function (o) {
    var label = o.kind + (o.name ? " \u2018" + o.name + "\u2019" : "");
    if (o.top_m !== null) {
      label += ", " + (o.base_m !== null ? o.base_m.toFixed(1) + "\u2013" : "up to ") +
        o.top_m.toFixed(1) + " m";
    }
    o.rings.forEach(function (rings) {
      L.polygon(rings, { color: o.edge, weight: 1, fillColor: o.colour, fillOpacity: 0.75,
        className: "eaoa-obstacle" }).bindTooltip(label).addTo(obstacles);
    });
  });
  var home = L.layerGroup();
  L.circleMarker(data.home, { radius: 7, color: "#000", weight: 2, fillColor: "#ffd400",
    fillOpacity: 1, className: "eaoa-home" }).bindTooltip("Home (take-off)").addTo(home);

  overlays["Area"] = area;
  overlays["No-fly zones (" + data.zones.length + ")"] = zones;
  overlays["Obstacles (" + data.obstacles.length + ")"] = obstacles;
  overlays["Home"] = home;

  // ------------------------------------------------------------------ the detour panel
  var body = document.getElementById("detour-body");
  var hint = document.getElementById("detour-hint");
  var selected = null;

  function kvList(items) {
    var dl = document.createElement("dl");
    dl.className = "kv";
    items.forEach(function (kv) {
      var dt = document.createElement("dt");
      dt.textContent = kv[0];
      var dd = document.createElement("dd");
      dd.textContent = kv[1];
      dl.appendChild(dt);
      dl.appendChild(dd);
    });
    return dl;
  }

  function show(title, items, imageId, why) {
    body.textContent = "";
    hint.hidden = true;
    var h = document.createElement("h3");
    h.textContent = title;
    body.appendChild(h);
    body.appendChild(kvList(items));
    var src = imageId && document.getElementById(imageId);
    if (src) {
      var img = document.createElement("img");
      img.id = "detour-heatmap";
      img.src = src.querySelector("img").src;
      img.alt = title + ": frontal heatmap";
      body.appendChild(img);
    } else {
      var p = document.createElement("p");
      p.className = "muted";
      p.textContent = why;
      body.appendChild(p);
    }
  }

  function showDetour(m, d, marker) {
    if (selected && selected.getElement()) { selected.getElement().classList.remove("selected"); }
    selected = marker;
    if (marker && marker.getElement()) { marker.getElement().classList.add("selected"); }
    show(d.title, d.items, d.image, d.decision
      ? "No heatmap picture of this decision in the page (drawn without pictures, or past " +
        "the cap on pictures for large fields)."
      : "No heatmap: " + m.name + " makes no frontal decision.");
  }

  function showPiece(m, piece, k) {
    show(m.name + " \u2014 detour piece " + (k + 1), [
      ["Flown length", piece.length_m.toFixed(2) + " m"],
      ["Highest point", piece.top_m.toFixed(2) + " m"]
    ], null, "No heatmap: no blocked run of " + m.name + " is matched to this piece.");
  }

  // ------------------------------------------------------------------ one layer per method
  var withDetours = 0;  // markers of several methods at one run sit side by side
  data.methods.forEach(function (m, i) {
    var group = L.layerGroup();
    var shift = m.detours.length ? 22 * withDetours++ : 0;
    if (m.path.length > 1) {
      L.polyline(m.path, pathStyle(m, { className: "eaoa-path eaoa-path-" + i }))
        .bindTooltip(m.name).addTo(group);
    }
    var markers = m.detours.map(function (d) {
      d.cells.forEach(function (c) {
        L.polygon(c, { color: m.colour, weight: 1, dashArray: "2 3", fill: false,
          interactive: false, className: "eaoa-blocked-" + i }).addTo(group);
      });
      var mk = L.marker(d.at, {
        icon: L.divIcon({ className: "eaoa-detour eaoa-detour-" + i, iconSize: [20, 20],
          iconAnchor: [10 - shift, 10],
          html: '<span style="color:' + m.colour + '">\u25c6</span>' }),
        title: d.title, alt: d.title, keyboard: true, riseOnHover: true
      });
      mk.on("click", function () { showDetour(m, d, mk); });
      mk.addTo(group);
      return mk;
    });
    m.pieces.forEach(function (piece, k) {
      var line = L.polyline(piece.points, pathStyle(m, { weight: 7, opacity: 0.4, dashArray: null,
        className: "eaoa-piece eaoa-piece-" + i }));
      line.on("click", function () {
        if (piece.detour !== null) { showDetour(m, m.detours[piece.detour], markers[piece.detour]); }
        else { showPiece(m, piece, k); }
      });
      line.addTo(group);
    });
    var swatch = '<span class="swatch" style="background:' + m.colour + '"></span>';
    var label = document.createElement("span");
    label.textContent = m.name;
    overlays[swatch + "Path: " + label.innerHTML] = group;
  });

  // ------------------------------------------------------------------ flights as flown (sim)
  (data.flown || []).forEach(function (f, i) {
    var group = L.layerGroup();
    if (f.track.length > 1) {
      L.polyline(f.track, { color: f.colour, weight: 2, opacity: 0.9, dashArray: "1 5",
        lineCap: "round", className: "eaoa-flown eaoa-flown-" + i })
        .bindTooltip(f.name + " (flown)").addTo(group);
    }
    f.events.forEach(function (e) {
      L.circleMarker(e.at, { radius: 5, color: f.colour, weight: 2, fillOpacity: 0.2,
        className: "eaoa-event eaoa-event-" + e.kind })
        .bindTooltip(f.name + ": " + e.kind + " \u2014 " + e.note).addTo(group);
    });
    var swatch = '<span class="swatch" style="background:' + f.colour + '"></span>';
    var label = document.createElement("span");
    label.textContent = f.name;
    overlays[swatch + "Flown: " + label.innerHTML] = group;
  });

  [area, zones, obstacles, home].forEach(function (l) { l.addTo(map); });
  Object.keys(overlays).forEach(function (k) { overlays[k].addTo(map); });
  L.control.layers(geo ? baseControl : null, overlays, { collapsed: false, position: "topright" })
    .addTo(map);
  L.control.scale({ metric: true, imperial: false }).addTo(map);
  map.fitBounds(data.bounds, { padding: [20, 20] });

  if (geo) {
    map.on("baselayerchange", function () { chosenByUser = true; });
    var pickBase = function () {
      if (chosenByUser) { return; }
      setBase(navigator.onLine ? bases.osm : noBase);
      baseNote.textContent = navigator.onLine ? "" : " (offline: no basemap)";
    };
    pickBase();
    window.addEventListener("online", pickBase);
    window.addEventListener("offline", pickBase);
  }

  // ------------------------------------------------------------------ readout under the cursor
  var Readout = L.Control.extend({
    options: { position: "bottomleft" },
    onAdd: function () {
      var div = L.DomUtil.create("div", "eaoa-readout");
      div.id = "readout";
      div.textContent = geo ? "lat/lon: move over the map" : "x/y [m]: move over the map";
      return div;
    }
  });
  var readout = new Readout().addTo(map);
  var readoutDiv = readout.getContainer();
  readoutDiv.appendChild(baseNote);
  map.on("mousemove", function (e) {
    var ll = e.latlng;
    if (geo) {
      readoutDiv.firstChild.textContent = "lat " + ll.lat.toFixed(7) + "\u00b0, lon " +
        ll.lng.toFixed(7) + "\u00b0";
    } else {
      readoutDiv.firstChild.textContent = "x " + ll.lng.toFixed(2) + " m, y " +
        ll.lat.toFixed(2) + " m (local)";
    }
  });

  // the comparison table: a row's method drawn on top and thicker while hovered
  Array.prototype.forEach.call(document.querySelectorAll("#comparison tbody tr"), function (tr) {
    var i = +tr.getAttribute("data-method");
    tr.addEventListener("mouseenter", function () {
      document.querySelectorAll(".eaoa-path-" + i).forEach(function (p) { p.classList.add("hot"); });
    });
    tr.addEventListener("mouseleave", function () {
      document.querySelectorAll(".eaoa-path-" + i).forEach(function (p) { p.classList.remove("hot"); });
    });
  });
  document.body.setAttribute("data-map-ready", "1");
})();
