package org.jheaps.array;
import java.util.*;
import org.jheaps.AddressableHeap;
/** A plain binary heap in an array with handles that know their place (for measurement builds only). */
public class BinaryArrayAddressableHeap<K, V> implements AddressableHeap<K, V> {
  private final Comparator<? super K> cmp;
  private Entry[] a = new BinaryArrayAddressableHeap.Entry[16];
  private int n = 0;
  public BinaryArrayAddressableHeap(Comparator<? super K> comparator) { cmp = comparator; }
  final class Entry implements Handle<K, V> {
    K key; V value; int at;
    Entry(K k, V v) { key = k; value = v; }
    public K getKey() { return key; }
    public V getValue() { return value; }
    public void setValue(V v) { value = v; }
    public void decreaseKey(K k) {
      if (at < 0) throw new IllegalArgumentException("invalid handle");
      if (cmp.compare(k, key) > 0) throw new IllegalArgumentException("larger key");
      key = k; up(at);
    }
    public void delete() {
      if (at < 0) throw new IllegalArgumentException("invalid handle");
      int i = at; Entry last = a[--n]; a[n] = null; at = -1;
      if (i < n) { a[i] = last; last.at = i; up(i); down(last.at); }
    }
  }
  private int c(Entry x, Entry y) { return cmp.compare(x.key, y.key); }
  private void up(int i) {
    Entry e = a[i];
    while (i > 0) { int p = (i - 1) >>> 1; if (c(e, a[p]) >= 0) break; a[i] = a[p]; a[i].at = i; i = p; }
    a[i] = e; e.at = i;
  }
  private void down(int i) {
    Entry e = a[i];
    for (;;) {
      int l = 2 * i + 1; if (l >= n) break;
      int m = (l + 1 < n && c(a[l + 1], a[l]) < 0) ? l + 1 : l;
      if (c(a[m], e) >= 0) break;
      a[i] = a[m]; a[i].at = i; i = m;
    }
    a[i] = e; e.at = i;
  }
  public Handle<K, V> insert(K key, V value) {
    if (n == a.length) a = Arrays.copyOf(a, 2 * n);
    Entry e = new Entry(key, value); a[n] = e; e.at = n; up(n++); return e;
  }
  public Handle<K, V> findMin() { if (n == 0) throw new NoSuchElementException(); return a[0]; }
  public Handle<K, V> deleteMin() {
    if (n == 0) throw new NoSuchElementException();
    Entry min = a[0]; Entry last = a[--n]; a[n] = null; min.at = -1;
    if (n > 0) { a[0] = last; last.at = 0; down(0); }
    return min;
  }
  public boolean isEmpty() { return n == 0; }
  public long size() { return n; }
  public void clear() { for (int i = 0; i < n; i++) a[i].at = -1; Arrays.fill(a, 0, n, null); n = 0; }
  public Comparator<? super K> comparator() { return cmp; }
  public Iterator<Handle<K, V>> handlesIterator() {
    List<Handle<K, V>> l = new ArrayList<>(); for (int i = 0; i < n; i++) l.add(a[i]); return l.iterator();
  }
}
