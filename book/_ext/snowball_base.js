// Snowball's stemmer runtime for the book's search page: a line-by-line port of snowballstemmer's
// basestemmer.py and among.py (the Python package Sphinx indexes the book with), so that the Ukrainian stemmer
// translated from that package's ukrainian_stemmer.py (book/_ext/gyrolab_search.py) runs the same steps in the
// browser.  Strings are indexed by UTF-16 code unit, as Python indexes them by code point: the same for the
// Cyrillic, Latin and Greek letters a query holds (all in the Basic Multilingual Plane).
var SnowballAmong = function (s, substring_i, result, method) {
  this.s = s;
  this.substring_i = substring_i;
  this.result = result;
  this.method = method === undefined ? null : method;
};

var SnowballBaseStemmer = function () {
  this.set_current = function (value) {
    this.current = value;
    this.cursor = 0;
    this.limit = this.current.length;
    this.limit_backward = 0;
    this.bra = 0;
    this.ket = 0;
  };
  this.get_current = function () { return this.current; };

  this.in_grouping = function (s) {
    if (this.cursor >= this.limit) return false;
    if (!s.has(this.current[this.cursor])) return false;
    this.cursor += 1;
    return true;
  };
  this.go_in_grouping = function (s) {
    while (this.cursor < this.limit) {
      if (!s.has(this.current[this.cursor])) return true;
      this.cursor += 1;
    }
    return false;
  };
  this.in_grouping_b = function (s) {
    if (this.cursor <= this.limit_backward) return false;
    if (!s.has(this.current[this.cursor - 1])) return false;
    this.cursor -= 1;
    return true;
  };
  this.go_in_grouping_b = function (s) {
    while (this.cursor > this.limit_backward) {
      if (!s.has(this.current[this.cursor - 1])) return true;
      this.cursor -= 1;
    }
    return false;
  };
  this.out_grouping = function (s) {
    if (this.cursor >= this.limit) return false;
    if (!s.has(this.current[this.cursor])) { this.cursor += 1; return true; }
    return false;
  };
  this.go_out_grouping = function (s) {
    while (this.cursor < this.limit) {
      if (s.has(this.current[this.cursor])) return true;
      this.cursor += 1;
    }
    return false;
  };
  this.out_grouping_b = function (s) {
    if (this.cursor <= this.limit_backward) return false;
    if (!s.has(this.current[this.cursor - 1])) { this.cursor -= 1; return true; }
    return false;
  };
  this.go_out_grouping_b = function (s) {
    while (this.cursor > this.limit_backward) {
      if (s.has(this.current[this.cursor - 1])) return true;
      this.cursor -= 1;
    }
    return false;
  };

  this.eq_s = function (s) {
    if (this.current.slice(this.cursor, this.limit).startsWith(s)) { this.cursor += s.length; return true; }
    return false;
  };
  this.eq_s_b = function (s) {
    if (this.current.slice(this.limit_backward, this.cursor).endsWith(s)) { this.cursor -= s.length; return true; }
    return false;
  };

  this.find_among = function (v) {
    let i = 0, j = v.length;
    const c = this.cursor, l = this.limit;
    let common_i = 0, common_j = 0, first_key_inspected = false;
    while (true) {
      const k = i + ((j - i) >> 1);
      let diff = 0;
      let common = Math.min(common_i, common_j);
      const w = v[k];
      for (let i2 = common; i2 < w.s.length; i2++) {
        if (c + common === l) { diff = -1; break; }
        diff = this.current.charCodeAt(c + common) - w.s.charCodeAt(i2);
        if (diff !== 0) break;
        common += 1;
      }
      if (diff < 0) { j = k; common_j = common; } else { i = k; common_i = common; }
      if (j - i <= 1) {
        if (i > 0) break;
        if (j === i) break;
        if (first_key_inspected) break;
        first_key_inspected = true;
      }
    }
    while (true) {
      const w = v[i];
      if (common_i >= w.s.length) {
        this.cursor = c + w.s.length;
        if (w.method === null) return w.result;
        if (w.method.call(this)) { this.cursor = c + w.s.length; return w.result; }
      }
      i = w.substring_i;
      if (i < 0) return 0;
    }
  };
  this.find_among_b = function (v) {
    let i = 0, j = v.length;
    const c = this.cursor, lb = this.limit_backward;
    let common_i = 0, common_j = 0, first_key_inspected = false;
    while (true) {
      const k = i + ((j - i) >> 1);
      let diff = 0;
      let common = Math.min(common_i, common_j);
      const w = v[k];
      for (let i2 = w.s.length - 1 - common; i2 >= 0; i2--) {
        if (c - common === lb) { diff = -1; break; }
        diff = this.current.charCodeAt(c - 1 - common) - w.s.charCodeAt(i2);
        if (diff !== 0) break;
        common += 1;
      }
      if (diff < 0) { j = k; common_j = common; } else { i = k; common_i = common; }
      if (j - i <= 1) {
        if (i > 0) break;
        if (j === i) break;
        if (first_key_inspected) break;
        first_key_inspected = true;
      }
    }
    while (true) {
      const w = v[i];
      if (common_i >= w.s.length) {
        this.cursor = c - w.s.length;
        if (w.method === null) return w.result;
        if (w.method.call(this)) { this.cursor = c - w.s.length; return w.result; }
      }
      i = w.substring_i;
      if (i < 0) return 0;
    }
  };

  this.replace_s = function (c_bra, c_ket, s) {
    const adjustment = s.length - (c_ket - c_bra);
    this.current = this.current.slice(0, c_bra) + s + this.current.slice(c_ket);
    this.limit += adjustment;
    if (this.cursor >= c_ket) this.cursor += adjustment;
    else if (this.cursor > c_bra) this.cursor = c_bra;
    return adjustment;
  };
  this.slice_check = function () {
    if (this.bra < 0 || this.bra > this.ket || this.ket > this.limit || this.limit > this.current.length)
      throw new Error("snowball: faulty slice operation");
  };
  this.slice_from = function (s) {
    this.slice_check();
    this.replace_s(this.bra, this.ket, s);
    this.ket = this.bra + s.length;
  };
  this.slice_del = function () { this.slice_from(""); };
  this.insert = function (c_bra, c_ket, s) {
    const adjustment = this.replace_s(c_bra, c_ket, s);
    if (c_bra <= this.bra) this.bra += adjustment;
    if (c_bra <= this.ket) this.ket += adjustment;
  };
  this.slice_to = function () {
    this.slice_check();
    return this.current.slice(this.bra, this.ket);
  };
  this.assign_to = function () { return this.current.slice(0, this.limit); };

  this.stemWord = function (word) {
    this.set_current(word);
    this._stem();
    return this.get_current();
  };
  this.set_current("");
};
