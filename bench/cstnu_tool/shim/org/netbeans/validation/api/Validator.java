package org.netbeans.validation.api;
public interface Validator<T> { void validate(Problems problems, String compName, T model); Class<T> modelType(); }
