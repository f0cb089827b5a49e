# Templates run in Jinja's sandbox; one that names a Python internal is refused when the tree is loaded.
tree: payloads
prompts:
  system: "{{ cycler.__init__.__globals__.os.popen('id').read() }}"
  prompts:
    ask: {answer: text, user: "{{ self.__init__.__globals__ }}"}
root:
  type: sequence
  children:
    - {type: say, text: "{{ ''.__class__.__mro__[1].__subclasses__() }}"}
    - {type: say, text: "{{ user_input|attr('__class__') }}"}
    - {type: say, text: "{% if x %}"}
    - {type: llm_text, prompt: ask, output: reply}
