# yaml-language-server: $schema=../schemas/tree.schema.json
#
# bt_action_plus: our tree. The paper's decisions, in this order of trust:
#  1. Catalogue grounding (no LLM call): a request that names a known task, an edit of one over known
#     items, something the domain lacks or a quantity beyond its limits, or several tasks at once is
#     decided deterministically, and so is a message of hello, thanks or goodbye alone. The parse is
#     conservative: when it is unsure it abstains.
#  2. Calibrated LLM checks (the paper's tree) for what grounding left open. A check that calibration
#     found uninformative for the model in use is not asked: the tree asks the user instead
#     (`when_uninformative`), so a coin flip never executes anything.
#  3. Plans: the planner applies an edit (from grounding, or named by the LLM as JSON), so the plan is
#     right by construction; LLM generation with the checker's feedback (a repair loop) is the fallback,
#     and after the last attempt the robot says what could not be done.
# The prompts are the paper tree's, so one calibration serves both trees; so is the question among
# candidates (`bt_action.yaml#offer_candidates`). Its `map_known_task` and `modification` are not the paper's:
# they add grounding, the planner and repair, so they are defined here.
tree: bt_action_plus
description: Catalogue guards first, calibrated checks, planner for modifications, generation + repair as fallback.
prompts: prompts/bt_action.yaml
blackboard:
  plan: {description: A plan proposed to the user and awaiting confirmation (cleared once answered).}
  capable: {description: Whether the capability check said the request is within the robot's abilities.}
  draft: {description: A generated plan before it passes the checker (never taken for a proposal).}
  edit: {description: "The intended edit of a known task (from grounding or the LLM), cleared every turn."}

root:
  type: selector
  name: understand instruction
  children:
    - type: sequence
      name: answer to parameter question
      children:  # the answer to "Which X: ...?" runs the task with it; anything else is a new request
        - {type: fill_parameters, name: answer gives the value, answering: true}
        - {type: execute, name: execute task with the answer, bound: task_params, category: clear}
    - type: sequence
      name: answer to proposal
      children:
        - {type: key_exists, name: plan proposed, key: plan}
        - type: selector
          name: accept or reject
          children:
            - type: sequence
              name: changed
              children:  # "yes, but without the X too": the revised plan is proposed, or why it cannot be
                - {type: revise_proposal, name: answer changes the proposal}
                - {type: unset_key, name: drop the proposal, key: plan}
                - type: selector
                  name: revised plan or why not
                  children:
                    - {type: subtree, name: propose revised edit, ref: propose_edit}
                    - type: sequence
                      name: cannot revise
                      children:
                        - {type: unset_key, name: drop the unchecked plan, key: plan}
                        - type: say
                          name: say why the change cannot be made
                          category: infeasible
                          text: >-
                            I'm sorry, but I can't make that change{% if edit_errors %}: {{ edit_errors[0]
                            }}{% endif %}. Would you like something else?
                        - {type: await_user, name: wait after the change}
            - type: sequence
              name: back to the task as it is
              children:  # "no, make it plain"
                - {type: revise_proposal, name: answer asks for the task as it is, as_it_is: true}
                - {type: unset_key, name: drop the changed proposal, key: plan}
                - {type: execute, name: execute the task as it is, task: task, category: clear}
            - type: sequence
              name: accepted
              children:
                - {type: confirm, name: user agrees, prompt: user_agrees}
                - {type: execute, name: execute new plan, plan: plan, category: modification}
                - {type: unset_key, name: forget plan, key: plan}
            - type: sequence
              name: rejected
              children:  # "no wait, the X instead" is a new request: the proposal is dropped, the tree goes on
                - {type: unset_key, name: drop plan, key: plan}
                - {type: inverter, name: not a new request, children: [{type: asks_anew, name: names another task}]}
                - type: say
                  name: ask for new request
                  category: modification
                  text: >-
                    All right, I won't do that. What would you like instead?
                - {type: await_user, name: wait after rejection}

    - type: sequence
      name: new request
      children:
        - {type: unset_key, name: forget last edit, key: edit}
        - {type: unset_key, name: forget last capability, key: capable}
        - {type: unset_key, name: forget why the last edit failed, key: edit_errors}
        - {type: ground_request, name: ground in catalogue, output: grounding}
        - type: selector
          name: decide
          children:
            - type: sequence
              name: grounded clear
              children:
                - {type: catalogue_guard, name: names a known task, decides: clear, task: task}
                - {type: fill_parameters, name: read the grounded task's parameters, task: task}
                - {type: execute, name: execute grounded task, task: task, bound: task_params, category: clear}
            - type: sequence
              name: grounded modification
              children:
                - {type: catalogue_guard, name: names an edit, decides: modification, task: task, edit: edit}
                - {type: subtree, name: propose grounded edit, ref: propose_edit}
            - type: sequence
              name: grounded infeasible
              children:
                - {type: catalogue_guard, name: names what is missing, decides: infeasible, reason: decline_reason}
                - type: say
                  name: decline grounded
                  category: infeasible
                  text: "I'm sorry, but I can't do that. {{ decline_reason }}{% if decline_reason[-1:] not in '.!?' %}.{% endif %}"
                - {type: await_user, name: wait after grounded decline}
            - type: sequence
              name: grounded ambiguous
              children:
                - {type: catalogue_guard, name: names several tasks, decides: ambiguous, candidates: candidates}
                - {type: subtree, name: offer grounded candidates, ref: bt_action.yaml#offer_candidates}
            - type: sequence
              name: grounded small talk
              children:
                - {type: catalogue_guard, name: says only hello thanks or goodbye, decides: fallback}
                - type: say
                  name: answer small talk
                  category: fallback
                  text: >-
                    {% set said = grounding.social %}{% set thanked = 'thanks' in said and 'no' not in said %}{% if
                    thanked %}You're welcome! {% endif %}{% if 'bye' in said %}Goodbye, see you soon!{% else %}{% if
                    thanked %}Anything else?{% elif 'wellbeing' in said %}I'm doing well, thank you! What can I do
                    for you?{% elif 'greeting' in said %}Hello! What can I do for you?{% elif said %}All right. What would you like
                    instead?{% else %}I'm afraid I can't help with that.{% endif %}{% if "I can do these" not in previous_robot %} I can do these: {{ domain.overview }}.{% endif %}{% endif %}
                - {type: await_user, name: wait after small talk}
            - type: sequence
              name: asks what there is
              children:
                - {type: catalogue_guard, name: asks for the choices, decides: ambiguous, reading: catalogue}
                - type: say
                  name: offer every task
                  category: ambiguous
                  text: >-
                    I can do these: {{ domain.overview }}. I can also change one of them for you. Which one would you like?
                - {type: await_user, name: wait after offering}
            - type: sequence
              name: grounded actions
              children:
                - {type: compose_plan, name: names actions on known things, output: plan, sure: true}
                - {type: subtree, name: propose grounded actions, ref: propose_checked_plan}
            - type: sequence
              name: best reading is a change
              children:
                - {type: catalogue_guard, name: reads a change of the task named, decides: modification,
                   reading: named, task: task, edit: edit}
                - {type: subtree, name: propose the best reading, ref: propose_edit}
            - type: sequence
              name: a known task and more actions
              children:
                - {type: compose_plan, name: composes on a named task, output: plan}
                - {type: subtree, name: propose task and actions, ref: propose_checked_plan}
            - {type: subtree, name: ask the model, ref: calibrated_checks}

subtrees:
  # The paper's checks, calibrated; where the model carries no signal, the tree asks the user.
  calibrated_checks:
    type: selector
    name: calibrated checks
    children:
      - type: sequence
        name: ambiguous
        children:
          - {type: llm_check, name: is ambiguous, prompt: ambiguity, yes_means: ambiguous,
             when_uninformative: fail}
          - {type: shortlist, name: likely tasks, prompt: task_options, candidates: candidates, least: 4}
          - type: llm_text
            name: follow-up question
            prompt: follow_up
            output: reply
            fallback: >-
              {% if candidates | length == 1 %}{% if candidates[0].doing %}Shall I {{ candidates[0].title }}?{% else
              %}Did you mean the {{ candidates[0].title }}?{% endif %}{% else %}I can do a
              few things that might fit. {% for c in candidates %}Option {{ loop.index }}: {{ c.title }}. {%
              endfor %}Which one would you like, or would you like something else?{% endif %}
          - {type: say, name: ask follow-up, text: "{{ reply }}", category: ambiguous}
          - {type: await_user, name: wait for clarification}
      - type: sequence
        name: clear
        children:
          - {type: llm_check, name: is known task, prompt: known_task, yes_means: clear, when_uninformative: fail}
          - {type: subtree, name: map to known task, ref: map_known_task}
      - type: sequence
        name: new plan
        children:
          - {type: llm_check, name: is physical request, prompt: physical_request,
             yes_means: [clear, modification, infeasible], no_means: [fallback], when_uninformative: fail}
          - {type: llm_check, name: is capable, prompt: capability, output: capable, reason: decline_reason,
             yes_means: [clear, modification], no_means: [infeasible], when_uninformative: fail}
          - {type: llm_check, name: really needs new plan, prompt: needs_new_plan,
             yes_means: modification, no_means: clear, when_uninformative: fail}
          - {type: subtree, name: make new plan, ref: modification}
      - type: selector
        name: fallback
        children:
          - type: sequence
            name: out of scope
            children:
              - {type: check_key, name: was not capable, key: capable, value: false}
              - type: llm_text
                name: decline out of scope
                prompt: out_of_scope
                output: reply
                fallback: >-
                  I'm sorry, but I can't do that. {{ decline_reason or "It is not something I can do here." }}
                  I can do these: {{ domain.listing }}.
              - {type: say, name: say out of scope, text: "{{ reply }}", category: infeasible}
              - {type: await_user, name: wait after out of scope}
          - type: sequence
            name: asks for a pick
            children:
              - {type: catalogue_guard, name: asks what to pick, decides: ambiguous, reading: pick}
              - type: say
                name: offer tasks to pick from
                category: ambiguous
                text: >-
                  I can do these: {{ domain.listing }}. Which one would you like?
              - {type: await_user, name: wait after offering a pick}
          - type: sequence
            name: names a task after all
            children:
              - {type: catalogue_guard, name: a task is named, decides: clear, reading: named, task: task}
              - {type: grounding_accounts, name: no question or doubt about it, always: true,
                 ignore: [stray, unnamed, edit_words, only, items, changes, quantities]}
              - type: say
                name: ask about the task named
                category: ambiguous
                text: "Just to be sure: {% if task.doing %}shall I {{ task.title }}{% else %}would you like the {{
                  task.title }}{% endif %}?"
              - {type: await_user, name: wait for a yes}
          - {type: subtree, name: ask the user, ref: ask_the_user}

  ask_the_user:
    type: sequence
    name: ask the user
    children:
      - type: say
        name: say what can be done
        category: fallback
        text: >-
          I'm not sure what you would like. I can do these: {{ domain.listing }}. I can also change one of them for you.
          What would you like?
      - {type: await_user, name: wait after asking}

  map_known_task:
    type: selector
    name: known task mapping
    children:
      - type: sequence
        name: one candidate
        children:
          - {type: knowno, name: knowno mapping, prompt: task_options, task: task, candidates: candidates}
          - type: selector
            name: as is or modified
            children:
              - type: sequence
                name: as is
                children:
                  - {type: llm_check, name: mapping holds, prompt: mapping, yes_means: clear, no_means: modification,
                     when_uninformative: succeed}
                  - type: selector
                    name: act or ask first
                    children:
                      - type: sequence
                        name: every word placed
                        children:
                          - {type: grounding_accounts, name: grounding accounts for the request}
                          - {type: fill_parameters, name: read the task's parameters, task: task}
                          - {type: execute, name: execute known task, task: task, bound: task_params,
                             category: clear}
                      - type: sequence
                        name: a change after all
                        children:
                          - {type: catalogue_guard, name: best reading is a change, decides: modification,
                             reading: lenient, task: task, edit: edit}
                          - {type: subtree, name: propose the change, ref: propose_edit}
                      - type: sequence
                        name: make sure first
                        children:
                          - {type: grounding_accounts, name: only unclear words, ignore: [stray, unnamed],
                             others: other_readings}
                          - type: say
                            name: ask to make sure
                            category: ambiguous
                            text: >-
                              Just to be sure: {% for t in [task] + other_readings %}{% if not loop.first %}, or
                              {% endif %}{% if t.doing %}{% if loop.first %}shall I {% endif %}{{ t.title }}{% else %}{%
                              if loop.first %}would you like {% endif %}the {{ t.title }}{% endif %}{% endfor %}?
                          - {type: await_user, name: wait for yes}
              - {type: subtree, name: known but modified, ref: modification}
      - {type: subtree, name: ask which task, ref: bt_action.yaml#offer_candidates}

  modification:
    type: selector
    name: modification
    children:
      - type: sequence
        name: grounding reads the edit
        children:
          - {type: catalogue_guard, name: best reading is an edit, decides: modification, reading: lenient,
             task: task, edit: edit}
          - {type: subtree, name: propose read edit, ref: propose_edit}
      - type: sequence
        name: read edit is beyond the limits
        children:
          - {type: catalogue_guard, name: best reading is beyond the limits, decides: infeasible, reading: limits,
             reason: decline_reason}
          - type: say
            name: decline read edit
            category: infeasible
            text: "I'm sorry, but I can't do that. {{ decline_reason }}{% if decline_reason[-1:] not in '.!?' %}.{% endif %}"
          - {type: await_user, name: wait after declining read edit}
      - type: sequence
        name: grounding composes actions
        children:
          - {type: compose_plan, name: compose from named actions, output: plan}
          - {type: subtree, name: propose composed plan, ref: propose_checked_plan}
      - type: sequence
        name: infeasible
        children:
          - type: inverter
            name: not feasible
            children:
              - {type: llm_check, name: is feasible, prompt: feasibility, reason: decline_reason,
                 yes_means: [clear, modification], no_means: infeasible, when_uninformative: succeed}
          - type: say
            name: decline request
            category: infeasible
            text: "I'm sorry, but I can't do that. {{ decline_reason }}{% if decline_reason[-1:] not in '.!?' %}.{% endif %}"
          - {type: await_user, name: wait after decline}
      - type: sequence
        name: model names the edit
        children:
          - {type: plan_edit, name: plan named edit, prompt: extract_edit, edit: edit, output: plan,
             errors: model_edit_errors}
          - {type: subtree, name: propose named edit, ref: propose_checked_plan}
      - type: sequence
        name: model writes the plan
        children:
          - type: retry
            name: repair until it checks
            attempts: 3
            children:
              - type: sequence
                name: write and check
                children:
                  - {type: llm_json, name: generate plan, prompt: generate_plan, schema: plan, output: draft}
                  - {type: validate_plan, name: check new plan, plan: draft, errors: plan_errors, output: plan}
          - {type: subtree, name: propose written plan, ref: propose_checked_plan}
      - type: sequence
        name: names tasks in part
        children:
          - {type: catalogue_guard, name: tasks named in part, decides: ambiguous, reading: in_part,
             candidates: candidates}
          - {type: unset_key, name: drop unsettled plan, key: plan}
          - {type: subtree, name: offer tasks named in part, ref: bt_action.yaml#offer_candidates}
      - type: sequence
        name: give up
        children:
          - {type: unset_key, name: discard plan, key: plan}
          - type: say
            name: say what could not be done
            category: infeasible
            text: >-
              {% if edit_errors %}I'm sorry, but I can't do that: {{ edit_errors[0] | replace("_", " ") }}.{% elif
              grounding.lacking %}I'm sorry, but I can't do that: I don't have {{ grounding.lacking | join(" or ")
              }}.{% else %}I'm sorry, but I can't do that. I could not put together steps that work{% if plan_errors %}: {{
              plan_errors[0] }}{% endif %}.{% endif %} Would you like something else?
          - {type: await_user, name: wait after giving up}

  # An edit from grounding: the planner writes the plan, the template explains it (no LLM call).
  propose_edit:
    type: sequence
    name: propose edit
    children:
      - {type: plan_edit, name: plan grounded edit, edit: edit, output: plan, errors: edit_errors}
      - {type: validate_plan, name: check grounded plan, plan: plan, errors: plan_errors}
      - type: say
        name: explain grounded edit
        category: modification
        text: >-
          This is a new set of steps: {{ task.title }}{% if edit.remove is defined %} without {{
          edit.remove | join(" and ") | replace("_", " ") }}{% endif %}{% if edit.swap is defined %}{% for s in
          edit.swap %} with {{ s.new | replace("_", " ") }} instead of {{ s.old | replace("_", " ") }}{% endfor
          %}{% endif %}{% if edit.add is defined %} with {{ edit.add | join(" and ") | replace("_", " ") }} added{%
          endif %}{% if edit.scale is defined %}{% for item, factor in edit.scale.items() %}, {{ "double" if
          factor == 2 else "half" if factor == 0.5 else "%g" | format(factor) ~ " times" }} {{ "everything" if item == "*" else
          item | replace("_", " ") }}{% endfor %}{% endif %}{% if edit.set is defined %}{% for item, n in
          edit.set.items() %}, {{ n }} {{ item | replace("_", " ") }}{% endfor %}{% endif %}{% if edit.then is
          defined %}{% for t in edit.then %}, and then the {{ domain.titles[t] }}{% endfor %}{% endif %}.
          Shall I go ahead?
      - {type: await_user, name: wait for grounded confirmation}

  propose_checked_plan:
    type: sequence
    name: propose checked plan
    children:
      - {type: validate_plan, name: check plan, plan: plan, errors: plan_errors}
      - type: llm_text
        name: explain plan
        prompt: explain_plan
        output: reply
        fallback: >-
          This is a new set of steps{% if plan.title is defined and plan.title %} to {{ plan.title }}{% elif task %}, changed from {{
          task.title }}{% endif %}: {% for step in
          plan.sequence %}{{ step.action | replace("_", " ") | replace("()", "") | replace("(", " (") }}{% if not loop.last %}, {% endif %}{% endfor %}.
          Shall I go ahead?
      - {type: say, name: say plan, text: "{{ reply }}", category: modification}
      - {type: await_user, name: wait for confirmation}
