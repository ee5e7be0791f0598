package org.jheaps;
import java.util.Comparator;
public interface AddressableHeap<K, V> {
  interface Handle<K, V> { K getKey(); V getValue(); void setValue(V v); void decreaseKey(K k); void delete(); }
  Handle<K, V> insert(K key, V value);
  Handle<K, V> findMin();
  Handle<K, V> deleteMin();
  boolean isEmpty();
  long size();
  void clear();
  Comparator<? super K> comparator();
}
